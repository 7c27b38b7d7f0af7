#include "problem/motor_schema.h"

#include <cmath>
#include <filesystem>

#include "problem/referenced_file.h"
#include "sixdof/input/value_text.h"
#include "sixdof/core/error.h"
#include "sixdof/input/read_context.h"
#include "sixdof/input/schema_builders.h"
#include "sixdof/problem/motor_curve.h"
#include "sixdof/problem/problem_spec.h"
#include "sixdof/vehicle/motor.h"

namespace sixdof {
namespace {

using M = MotorSpec;

BatesGrains GrainsOf(const M& m) {
  return {m.grain_count,          m.grain_density_kgpm3, m.grain_outer_radius_m,
          m.grain_inner_radius_m, m.grain_height_m,      m.grain_separation_m,
          m.grain_radial_only};
}

/// The curve from thrust_file, or the inline one, checked.
void FinishCurve(M& m, ReadScope& scope) {
  if (!m.thrust_file.empty()) {
    if (scope.Given("time_s") || scope.Given("thrust_n")) {
      scope.Issue("thrust_file", "either thrust_file or inline time_s and thrust_n, not both");
      return;
    }
    ReadReferencedFile(scope, "thrust_file", m.thrust_file, [&](const std::filesystem::path& path) {
      const ThrustCurveFile file = ReadThrustCurveFileWithHeader(path, m.thrust_file);
      m.time_s = file.curve.time_s;
      m.thrust_n = file.curve.thrust_n;
    });
    return;
  }
  if (m.time_s.empty() && m.thrust_n.empty()) {
    scope.Issue("thrust_file",
                "a thrust curve: thrust_file (RASP .eng or CSV time_s,thrust_n) or inline "
                "time_s and thrust_n");
    return;
  }
  // A list its own check refused was left empty (and reported): nothing more to say.
  if ((scope.Given("time_s") && m.time_s.empty()) ||
      (scope.Given("thrust_n") && m.thrust_n.empty())) {
    return;
  }
  if (m.time_s.size() != m.thrust_n.size()) {
    scope.Issue("thrust_n", "one thrust per time (" + std::to_string(m.time_s.size()) + ")");
    return;
  }
  try {
    CheckThrustCurve({m.time_s, m.thrust_n}, scope.context().file(), scope.Path(""),
                     scope.LineOf("time_s"));
  } catch (const InputError& e) {
    for (const InputIssue& issue : e.issues()) scope.context().AddIssue(issue);
  }
}

void FinishMotor(void* item, ReadScope& scope) {
  M& m = As<M>(item);
  m.line = scope.line();
  FinishCurve(m, scope);
  if (m.grain_count > 0) {
    const auto positive = [&](std::string_view key, double v) {
      if (!(v > 0.0)) scope.Issue(key, "a number > 0 for BATES grains (grain_count > 0)");
    };
    positive("grain_density_kgpm3", m.grain_density_kgpm3);
    positive("grain_outer_radius_m", m.grain_outer_radius_m);
    positive("grain_height_m", m.grain_height_m);
    if (!(m.grain_inner_radius_m < m.grain_outer_radius_m)) {
      scope.Issue("grain_inner_radius_m",
                  "a bore radius below grain_outer_radius_m = " +
                      FormatDouble(m.grain_outer_radius_m));
    }
    if (!m.propellant_mass_kg && m.grain_density_kgpm3 > 0.0 &&
        m.grain_inner_radius_m < m.grain_outer_radius_m && m.grain_height_m > 0.0) {
      m.propellant_mass_kg = GrainsPropellantMass(GrainsOf(m));
    }
  } else if (!m.propellant_mass_kg) {
    scope.Issue("propellant_mass_kg",
                "the propellant mass (kg), or BATES grains (grain_count and their dimensions)");
  }
  if (m.nozzle_exit_area_m2 == 0.0 && m.vacuum_thrust) {
    scope.Issue("nozzle_exit_area_m2", "a nozzle exit area > 0 with vacuum_thrust = true");
  }
}

/// The thrust curve, its timing and the propellant.
std::vector<SchemaKey> ThrustKeys() {
  return {
       Key<&M::name>("name", "", "a name for messages and outputs"),
       Key<&M::thrust_file>("thrust_file", "",
                            "RASP .eng or CSV (time_s,thrust_n) thrust curve, relative to the "
                            "problem file; read into time_s and thrust_n")
           .InputOnly(),
       Key<&M::time_s>("time_s", "s", "thrust curve times from ignition, strictly increasing")
           .Check({Finite(), AtLeast(0.0)}),
       Key<&M::thrust_n>("thrust_n", "N", "thrust at each time (linear between, 0 outside)")
           .Check({Finite(), AtLeast(0.0)}),
       Key<&M::ignition_time_s>("ignition_time_s", "s", "time of ignition")
           .Check({Finite()}),
       Key<&M::stage>("stage", "",
                      "the stage it belongs to: 1 the first, k > 1 that of upper_stage[k-1]")
           .Check({AtLeast(1.0), AtMost(100.0)})
           .DefaultDoc("1"),
       Key<&M::ignition_delay_s>("ignition_delay_s", "s",
                                 "an upper stage's motor: ignition this long after the "
                                 "separation that starts its stage")
           .Check({Finite(), AtLeast(0.0)})
           .DefaultDoc("0"),
       Key<&M::thrust_scale>("thrust_scale", "", "multiplies the thrust (a specific-impulse scale: the mass flow is the curve's)")
           .Check({Finite(), Greater(0.0)}),
       Key<&M::burn_time_s>("burn_time_s", "s",
                            "the curve flown in this time at the same impulse (a warm or cold "
                            "grain: thrust x curve end / burn_time_s)")
           .Check({Finite(), Greater(0.0)})
           .DefaultDoc("the curve's end"),
       Key<&M::propellant_mass_kg>("propellant_mass_kg", "kg", "propellant at ignition")
           .Check({Finite(), Greater(0.0)})
           .DefaultDoc("the grains' mass"),
       Key<&M::exhaust_velocity_mps>("exhaust_velocity_mps", "m/s",
                                     "effective exhaust velocity: mass flow = thrust / v_e")
           .Check({Finite(), Greater(0.0)})
           .DefaultDoc("total impulse / propellant mass")};
}

/// The nozzle, the thrust line, the case and the grains.
std::vector<SchemaKey> BodyKeys() {
  return {
       Key<&M::nozzle_exit_area_m2>("nozzle_exit_area_m2", "m^2",
                                    "A_exit: pressure thrust and roll jet damping")
           .Check({Finite(), AtLeast(0.0)}),
       Key<&M::vacuum_thrust>("vacuum_thrust", "",
                              "the curve is vacuum thrust: F = F_vac - p_ambient A_exit"),
       Key<&M::nozzle_station_m>("nozzle_station_m", "m", "body station of the nozzle exit")
           .Check({Finite()}),
       Key<&M::propellant_station_m>("propellant_station_m", "m",
                                     "body station of the propellant's centre")
           .Check({Finite()})
           .DefaultDoc("nozzle_station_m"),
       Key<&M::misalignment_y_deg>("misalignment_y_deg", "deg",
                                   "thrust line's angle toward +y_B (thrust asymmetry)")
           .Check({Finite(), Greater(-45.0), Less(45.0)}),
       Key<&M::misalignment_z_deg>("misalignment_z_deg", "deg", "... toward +z_B")
           .Check({Finite(), Greater(-45.0), Less(45.0)}),
       Key<&M::offset_y_m>("offset_y_m", "m", "thrust line's lateral offset at the nozzle, y_B")
           .Check({Finite()}),
       Key<&M::offset_z_m>("offset_z_m", "m", "... z_B").Check({Finite()}),
       Key<&M::case_mass_kg>("case_mass_kg", "kg", "motor case and nozzle (not in [vehicle])")
           .Check({Finite(), AtLeast(0.0)}),
       Key<&M::case_station_m>("case_station_m", "m", "body station of the case's centre")
           .Check({Finite()})
           .DefaultDoc("propellant_station_m"),
       Key<&M::case_inertia_axial_kgm2>("case_inertia_axial_kgm2", "kg m^2",
                                        "case's axial inertia about its centre")
           .Check({Finite(), AtLeast(0.0)}),
       Key<&M::case_inertia_transverse_kgm2>("case_inertia_transverse_kgm2", "kg m^2",
                                             "case's transverse inertia about its centre")
           .Check({Finite(), AtLeast(0.0)}),
       Key<&M::grain_count>("grain_count", "",
                            "BATES grains (hollow cylinders); 0: the propellant is a point mass")
           .Check({AtLeast(0.0), AtMost(100.0)}),
       Key<&M::grain_density_kgpm3>("grain_density_kgpm3", "kg/m^3", "grain density")
           .Check({Finite(), AtLeast(0.0)}),
       Key<&M::grain_outer_radius_m>("grain_outer_radius_m", "m", "grain outer radius")
           .Check({Finite(), AtLeast(0.0)}),
       Key<&M::grain_inner_radius_m>("grain_inner_radius_m", "m", "initial bore radius")
           .Check({Finite(), AtLeast(0.0)}),
       Key<&M::grain_height_m>("grain_height_m", "m", "initial height of one grain")
           .Check({Finite(), AtLeast(0.0)}),
       Key<&M::grain_separation_m>("grain_separation_m", "m", "gap between grains")
           .Check({Finite(), AtLeast(0.0)}),
       Key<&M::grain_radial_only>("grain_radial_only", "",
                                  "only the bore burns (the ends are inhibited)")};
}

}  // namespace

const Schema& MotorSchema() {
  static const Schema schema = [] {
    std::vector<SchemaKey> keys = ThrustKeys();
    for (SchemaKey& key : BodyKeys()) keys.push_back(std::move(key));
    return SchemaOf<M>("[[motor]] table", std::move(keys), {}, &FinishMotor);
  }();
  return schema;
}

}  // namespace sixdof
