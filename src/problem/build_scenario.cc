#include "sixdof/problem/build_scenario.h"

#include <cmath>
#include <string_view>
#include <utility>

#include "problem/build_environment.h"
#include "problem/build_vehicle.h"
#include "problem/scalar_source.h"
#include "sixdof/core/units.h"
#include "sixdof/dynamics/initial_state.h"
#include "sixdof/input/input_file.h"
#include "sixdof/math/rotation.h"

namespace sixdof {
namespace {

EarthModel BuildEarth(const EarthSpec& e, double epoch_time_s) {
  const double omega = e.rotation ? e.rotation_rate_radps : 0.0;
  EarthModel earth;
  if (e.model == "sphere") {
    const double gm = e.surface_gravity_mps2 ? *e.surface_gravity_mps2 * e.radius_m * e.radius_m
                                             : e.gm_m3ps2;
    earth = EarthModel::Sphere(e.radius_m, gm, omega);
    if (e.gravity == "j2") {
      earth.gravity = GravityModel::kJ2;
      earth.j2 = e.j2;
    }
  } else {
    earth = EarthModel::Wgs84(omega);
    earth.gm_m3ps2 = e.gm_m3ps2;
    earth.semi_major_axis_m = e.semi_major_axis_m;
    earth.flattening = e.flattening;
    earth.j2 = e.j2;
    earth.gravity = e.gravity == "inverse_square" ? GravityModel::kInverseSquare : GravityModel::kJ2;
  }
  if (e.gravity == "none") earth.gravity = GravityModel::kNone;
  earth.epoch_time_s = epoch_time_s;
  return earth;
}

/// The launcher along elevation/azimuth at the initial position (after the initial state).
template <typename T>
Launcher<T> BuildLauncher(const LauncherSpec& l, const Model<T>& model, const T& t0,
                          const StateVector<T>& y0) {
  Launcher<T> launcher;
  if (!l.present()) return launcher;
  launcher.length_m = *l.length_m;
  launcher.friction_coefficient = l.friction_coefficient.value_or(0.0);
  launcher.allow_roll = l.allow_roll.value_or(false);
  const Mat3<T> R_IE = model.earth.CalcR_IE(t0);
  launcher.direction_E = R_IE.transpose() * AttitudeR_IB(y0).col(0);  // the body axis
  launcher.origin_E = R_IE.transpose() * PositionI(y0);
  launcher.initial_cg_station_m = CgStationAt(model, t0);
  return launcher;
}

IntegratorOptions BuildIntegrator(const IntegratorSpec& i, const DynamicsSpec& d) {
  IntegratorOptions o;
  o.method = i.method == "rk4"      ? IntegratorMethod::kRk4
             : i.method == "fnol3"  ? IntegratorMethod::kFnol3
             : i.method == "dop853" ? IntegratorMethod::kDop853
                                    : IntegratorMethod::kDopri5;
  o.relative_tolerance = i.relative_tolerance;
  o.absolute_tolerance = i.absolute_tolerance;
  o.initial_step_s = i.initial_step_s;
  o.max_step_s = i.max_step_s;
  o.min_step_s = i.min_step_s;
  o.fixed_step_s = i.step_s;
  o.max_steps = i.max_steps;
  o.orthogonality_correction = d.orthogonality_correction;
  o.orthogonality_iterations = d.orthogonality_iterations;
  o.fnol3_mode = i.fnol3_mode;
  o.fnol3_ene = i.fnol3_ene;
  o.fnol3_error_control = i.fnol3_error == "relative" ? 0.0
                          : i.fnol3_error == "mixed"  ? i.fnol3_mixed_below
                                                      : -1.0;
  o.fnol3_length_unit_m = i.fnol3_length_unit_m;
  return o;
}

}  // namespace

template <typename T>
Scenario<T> BuildScenario(const ProblemSpec& spec, const ParameterSeeds<T>& seeds) {
  ScalarSource<T> get(seeds, spec.source_file);
  Scenario<T> s;
  s.model.earth = BuildEarth(spec.earth, spec.initial.time_s);
  s.model.atmosphere = BuildAtmosphere(spec.atmosphere);
  s.model.wind = BuildWind(spec.wind, spec.atmosphere);
  s.model.body_axes = spec.dynamics.body_axes == "nonrolling" ? BodyAxes::kNonrolling
                                                              : BodyAxes::kRolling;
  BuildVehicle(spec, get, &s.model);
  s.initial_time_s = T(spec.initial.time_s);

  const InitialSpec& in = spec.initial;
  // On a launcher only the roll rate is read (with allow_roll): q and r are the Earth's.
  const bool launcher = spec.launcher.present();
  const bool launch_roll = launcher && spec.launcher.allow_roll.value_or(false);
  const Vec3<T> rates(launcher && !launch_roll ? T(0.0) : get("initial.p_radps", in.p_radps),
                      launcher ? T(0.0) : get("initial.q_radps", in.q_radps),
                      launcher ? T(0.0) : get("initial.r_radps", in.r_radps));
  if (in.type == "report") {
    ReportInitialConditions<T> ic;
    ic.altitude_m = get("initial.altitude_m", in.altitude_m);
    ic.speed_earth_mps = get("initial.speed_earth_mps", in.speed_earth_mps);
    ic.azimuth_rad = get("initial.azimuth_deg", in.azimuth_deg) * T(units::kDegToRad);
    ic.flight_path_angle_rad =
        get("initial.flight_path_angle_deg", in.flight_path_angle_deg) * T(units::kDegToRad);
    ic.latitude_rad = get("initial.latitude_deg", in.latitude_deg) * T(units::kDegToRad);
    ic.longitude_rad = get("initial.longitude_deg", in.longitude_deg) * T(units::kDegToRad);
    ic.aoa_plane_rad = get("initial.aoa_plane_deg", in.aoa_plane_deg) * T(units::kDegToRad);
    ic.total_aoa_rad = get("initial.total_aoa_deg", in.total_aoa_deg) * T(units::kDegToRad);
    ic.aero_roll_rad = get("initial.aero_roll_deg", in.aero_roll_deg) * T(units::kDegToRad);
    ic.rates_B = rates;
    s.initial_state = CalcReportInitialState(s.model, ic, T(in.time_s));
  } else {
    GeodeticInitialConditions<T> ic;
    ic.position = {get("initial.latitude_deg", in.latitude_deg) * T(units::kDegToRad),
                   get("initial.longitude_deg", in.longitude_deg) * T(units::kDegToRad),
                   get("initial.altitude_m", in.altitude_m)};
    ic.velocity_earth_N = Vec3<T>(get("initial.velocity_north_mps", in.velocity_north_mps),
                                  get("initial.velocity_east_mps", in.velocity_east_mps),
                                  get("initial.velocity_down_mps", in.velocity_down_mps));
    ic.yaw_rad = get("initial.yaw_deg", in.yaw_deg) * T(units::kDegToRad);
    ic.pitch_rad = get("initial.pitch_deg", in.pitch_deg) * T(units::kDegToRad);
    ic.roll_rad = get("initial.roll_deg", in.roll_deg) * T(units::kDegToRad);
    ic.rates_B = rates;
    ic.rates_relative_to_earth = in.rates_relative_to == "earth";
    if (spec.launcher.present()) {
      // On the launcher: at rest on the Earth, along its axis; only roll (allow_roll).
      ic.velocity_earth_N = Vec3<T>::Zero();
      const LauncherSpec& l = spec.launcher;
      ic.yaw_rad = get("launcher.azimuth_deg", l.azimuth_deg.value_or(0.0)) * T(units::kDegToRad);
      ic.pitch_rad = get("launcher.elevation_deg", l.elevation_deg.value_or(90.0)) *
                     T(units::kDegToRad);
      ic.rates_B = rates;
      ic.rates_relative_to_earth = true;
    }
    s.initial_state = CalcGeodeticInitialState(s.model, ic, T(in.time_s));
  }
  s.model.launcher = BuildLauncher(spec.launcher, s.model, s.initial_time_s, s.initial_state);

  s.integrator = BuildIntegrator(spec.integrator, spec.dynamics);
  s.integrator.max_wall_time_s = CurrentInputPolicy().max_run_time_s;  // a guard, README "Limits"
  s.output.every_s = spec.output.every_s;
  s.output.every_steps = spec.output.every_steps;
  s.termination.time_s = spec.termination.time_s;
  s.termination.altitude_m = spec.termination.altitude_m;
  if (spec.termination.total_aoa_deg) {
    s.termination.total_aoa_rad = *spec.termination.total_aoa_deg * units::kDegToRad;
  }
  get.CheckAllUsed(spec.source_file);
  return s;
}

template Scenario<double> BuildScenario<double>(const ProblemSpec&, const ParameterSeeds<double>&);
template Scenario<Jet> BuildScenario<Jet>(const ProblemSpec&, const ParameterSeeds<Jet>&);

}  // namespace sixdof
