// The cross-field checks of a powered problem and its launcher (issue #13), called by
// CheckLimits: what the per-key checks and the [[motor]] table's own finish cannot see.

#include <cmath>
#include <string>

#include "problem/validate_limits.h"
#include "sixdof/input/value_text.h"
#include "sixdof/problem/problem_schema.h"

namespace sixdof::internal {
namespace {

/// A motor's stations (nozzle, propellant, case, the grain stack's ends) within the body.
/// (An upper stage's motor: within that stage's body.)
void CheckMotorInBody(const ProblemSpec& spec, std::size_t k, const FailFunction& fail) {
  const MotorSpec& m = spec.motors[k];
  const std::size_t stage = static_cast<std::size_t>(m.stage.value_or(1));
  if (stage > spec.upper_stages.size() + 1) return;  // CheckStaging reports it
  const VehicleSpec& v = stage == 1 ? spec.vehicle : spec.upper_stages[stage - 2].vehicle;
  const std::string owner = stage == 1 ? "" : "upper_stage[" + std::to_string(stage - 1) + "].";
  if (!v.aft_station_m || !v.nose_station_m) return;
  const std::string prefix = "motor[" + std::to_string(k + 1) + "].";  // as the reader names it
  const std::string body = "a station within the body, from " + owner +
                           "vehicle.aft_station_m = " + FormatDouble(*v.aft_station_m) + " to " +
                           owner + "vehicle.nose_station_m = " + FormatDouble(*v.nose_station_m) +
                           " m";
  const auto inside = [&](const std::string& key, double x, const std::string& what) {
    if (x < *v.aft_station_m || x > *v.nose_station_m) {
      fail(prefix + key, FormatDouble(x), what.empty() ? body : what + ": " + body);
    }
  };
  inside("nozzle_station_m", m.nozzle_station_m, "");
  const double propellant = m.propellant_station_m.value_or(m.nozzle_station_m);
  if (m.propellant_station_m) inside("propellant_station_m", propellant, "");
  if (m.case_station_m) inside("case_station_m", *m.case_station_m, "");
  if (m.grain_count > 0) {
    const double half = 0.5 * (m.grain_count * m.grain_height_m +
                                (m.grain_count - 1) * m.grain_separation_m);
    inside("propellant_station_m", propellant - half, "the aft end of the grains");
    inside("propellant_station_m", propellant + half, "the forward end of the grains");
  }
}

void CheckLauncher(const ProblemSpec& spec, const FailFunction& fail) {
  const LauncherSpec& l = spec.launcher;
  if (!l.present()) {
    if (l.elevation_deg || l.azimuth_deg || l.friction_coefficient || l.allow_roll) {
      fail("launcher.length_m", "", "the launcher's travel length (m) with any [launcher] key");
    }
    return;
  }
  if (!(*l.length_m > 0.0)) {
    fail("launcher.length_m", FormatDouble(*l.length_m), "a travel length > 0 (m)");
  }
  if (!l.elevation_deg) {
    fail("launcher.elevation_deg", "", "the launcher's elevation (deg) with launcher.length_m");
  } else if (!(*l.elevation_deg > 0.0 && *l.elevation_deg <= 90.0)) {
    fail("launcher.elevation_deg", FormatDouble(*l.elevation_deg), "an elevation in (0, 90] deg");
  }
  if (l.friction_coefficient && !(*l.friction_coefficient >= 0.0)) {
    fail("launcher.friction_coefficient", FormatDouble(*l.friction_coefficient), ">= 0");
  }
  if (spec.initial.type != "geodetic") {
    fail("initial.type", spec.initial.type, "\"geodetic\" with a [launcher]");
  }
  if (spec.dynamics.body_axes != "rolling") {
    fail("dynamics.body_axes", spec.dynamics.body_axes, "\"rolling\" with a [launcher]");
  }
  const char* set_by_launcher[] = {"initial.velocity_north_mps", "initial.velocity_east_mps",
                                   "initial.velocity_down_mps",  "initial.yaw_deg",
                                   "initial.pitch_deg",          "initial.q_radps",
                                   "initial.r_radps"};
  // Non-zero values only: a resolved copy writes these keys back at 0 and must run again.
  for (const char* key : set_by_launcher) {
    const double value = GetScalar(spec, key).value_or(0.0);
    if (value != 0.0) {
      fail(key, FormatDouble(value),
           "0 (left out) with a [launcher]: the vehicle starts at rest along the launcher's "
           "azimuth_deg and elevation_deg");
    }
  }
  if (!l.allow_roll.value_or(false) && spec.initial.p_radps != 0.0) {
    fail("initial.p_radps", FormatDouble(spec.initial.p_radps),
         "0 on a launcher without allow_roll (the spin rate relative to the Earth)");
  }
}

}  // namespace

void CheckPowered(const ProblemSpec& spec, const FailFunction& fail) {
  CheckLauncher(spec, fail);
  CheckStaging(spec, fail);
  for (std::size_t k = 0; k < spec.motors.size(); ++k) CheckMotorInBody(spec, k, fail);
  const VehicleSpec& v = spec.vehicle;
  if (v.aft_station_m && v.nose_station_m && !(*v.aft_station_m < *v.nose_station_m)) {
    fail("vehicle.nose_station_m", FormatDouble(*v.nose_station_m),
         "a station forward of vehicle.aft_station_m = " + FormatDouble(*v.aft_station_m));
  }
  if (!spec.motors.empty() && spec.dynamics.body_axes == "nonrolling" &&
      v.inertia_y_kgm2 != v.inertia_z_kgm2) {
    fail("vehicle.inertia_z_kgm2", FormatDouble(v.inertia_z_kgm2),
         "I_z = I_y for the non-rolling frame");
  }
}

}  // namespace sixdof::internal
