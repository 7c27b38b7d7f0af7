#include "sixdof/problem/build_scenario.h"

#include "sixdof/input/input_file.h"

#include <cmath>
#include <set>
#include <string_view>
#include <utility>

#include "sixdof/core/error.h"
#include "sixdof/core/scalar.h"
#include "sixdof/core/units.h"
#include "sixdof/math/rotation.h"
#include "sixdof/math/table.h"
#include "sixdof/problem/table_paths.h"
#include "sixdof/dynamics/initial_state.h"

namespace sixdof {
namespace {

/// Reads problem scalars, substituting seeded ones, and remembers which seeds were used.
template <typename T>
class ScalarSource {
 public:
  ScalarSource(const ParameterSeeds<T>& seeds, std::string file)
      : seeds_(seeds), file_(std::move(file)) {}
  T operator()(std::string_view path, double value) {
    const auto it = seeds_.find(path);
    if (it == seeds_.end()) return T(value);
    used_.insert(std::string(path));
    return it->second;
  }
  /// The seeded "<section>.values[k]" of a tabulated coefficient, as node deltas (seed minus
  /// the tabulated value). Only linear tables are linear in their values.
  std::vector<NolNodeDelta<T>> NodeDeltas(const std::string& section, const TableSpec& t) {
    std::vector<NolNodeDelta<T>> deltas;
    const std::string prefix = section + ".values[";
    for (auto it = seeds_.lower_bound(prefix);
         it != seeds_.end() && std::string_view(it->first).starts_with(prefix); ++it) {
      const auto node = ParseTableValuePath(it->first);
      if (!node || node->second >= t.values.size()) continue;  // reported by CheckAllUsed
      if (t.interpolation != "linear") {
        throw InputError(InputIssue{file_, it->first, t.line, t.interpolation,
                                    "a table with interpolation = \"linear\" to fit one of its "
                                    "values (a monotone cubic is not linear in its values; fit " +
                                        section + ".scale instead)"});
      }
      std::vector<double> unit(t.values.size(), 0.0);
      unit[node->second] = 1.0;
      deltas.push_back({std::make_shared<const Table>(it->first, t.axes, std::move(unit)),
                        it->second - T(t.values[node->second])});
      used_.insert(it->first);
    }
    return deltas;
  }
  void CheckAllUsed(const std::string& file) const {
    std::vector<InputIssue> issues;
    for (const auto& [path, value] : seeds_) {
      if (used_.count(path) == 0) {
        issues.push_back({file, path, 0, std::to_string(Value(value)),
                          "a problem scalar that this problem uses (it would have no effect)"});
      }
    }
    if (!issues.empty()) throw InputError(issues);
  }

 private:
  const ParameterSeeds<T>& seeds_;
  std::string file_;  ///< for messages
  std::set<std::string, std::less<>> used_;
};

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

Interpolation InterpolationOf(const TableSpec& t) {
  return t.interpolation == "monotone_cubic" ? Interpolation::kMonotoneCubic : Interpolation::kLinear;
}

AtmosphereModel BuildAtmosphere(const AtmosphereSpec& a) {
  AtmosphereModel atmosphere;
  if (a.density_deviation) {
    const TableSpec& d = *a.density_deviation;
    if (d.constant) {
      atmosphere.density_deviation = LinearTable1D({0.0, 1.0}, {*d.constant * d.scale, *d.constant * d.scale});
    } else {
      std::vector<double> values = d.values;
      for (double& v : values) v *= d.scale;
      atmosphere.density_deviation = LinearTable1D(d.axes.front(), values);
    }
  }
  if (a.model == "ardc1959") atmosphere.kind = AtmosphereKind::kArdc1959;
  if (a.model == "constant") {
    atmosphere.kind = AtmosphereKind::kConstant;
    atmosphere.constant = {a.density_kgpm3, a.pressure_pa, a.temperature_k, a.speed_of_sound_mps};
  }
  return atmosphere;
}

WindModel BuildWind(const WindSpec& w) {
  if (w.model == "constant") {
    if (w.speed_mps) {
      return WindModel::FromSpeedAndAzimuth(*w.speed_mps,
                                            w.from_azimuth_deg.value_or(0.0) * units::kDegToRad);
    }
    return WindModel::Constant(w.north_mps.value_or(0.0), w.east_mps.value_or(0.0));
  }
  WindModel wind;
  if (w.model != "table") return wind;
  if (!w.speed_mps_table.empty()) {
    std::vector<double> azimuth_rad;
    for (double deg : w.from_azimuth_deg_table) azimuth_rad.push_back(deg * units::kDegToRad);
    wind.speed_azimuth = true;
    wind.first = LinearTable1D(w.altitude_m, w.speed_mps_table);
    wind.second = LinearTable1D(w.altitude_m, azimuth_rad);
  } else {
    wind.first = LinearTable1D(w.altitude_m, w.north_mps_table);
    wind.second = LinearTable1D(w.altitude_m, w.east_mps_table);
  }
  return wind;
}

template <typename T>
NolAero<T> BuildNolAero(const AeroSpec& a, ScalarSource<T>& get) {
  NolAero<T> m;
  m.reference_area_m2 = get("aero.reference_area_m2", a.reference_area_m2);
  m.reference_length_m = get("aero.reference_length_m", a.reference_length_m);
  m.fin_cant_rad = get("aero.fin_cant_deg", a.fin_cant_deg) * T(units::kDegToRad);
  m.cxdelta2 = get("aero.cxdelta2_per_rad2", a.cxdelta2_per_rad2);
  m.asymmetry_a_rad = get("aero.asymmetry_a_deg", a.asymmetry_a_deg) * T(units::kDegToRad);
  m.asymmetry_b_rad = get("aero.asymmetry_b_deg", a.asymmetry_b_deg) * T(units::kDegToRad);
  m.roll_symmetry = a.roll_symmetry_deg == 90    ? RollSymmetry::k90
                    : a.roll_symmetry_deg == 180 ? RollSymmetry::k180
                                                 : RollSymmetry::k360;
  m.minimum_airspeed_mps = a.minimum_airspeed_mps;
  for (int c = 0; c < kNumNolCoefficients; ++c) {
    const auto it = a.tables.find(NolCoefficientName(c));
    if (it == a.tables.end()) continue;
    const TableSpec& t = it->second;
    const std::string path = std::string("aero.") + NolCoefficientName(c);
    NolCoefficientData<T>& data = m.coefficients[static_cast<std::size_t>(c)];
    data.scale = get(path + ".scale", t.scale);
    if (t.constant) {
      data.constant = get(path + ".constant", *t.constant);
    } else {
      data.table = std::make_shared<const Table>(path, t.axes, t.values, InterpolationOf(t));
      data.node_deltas = get.NodeDeltas(path, t);
    }
  }
  return m;
}

template <typename T>
AeroModel<T> BuildAero(const AeroSpec& a, ScalarSource<T>& get) {
  AeroModel<T> aero;
  aero.force_free_above_m = a.force_free_above_m;
  aero.damping_rates = a.damping_rates == "air_relative" ? DampingRates::kAirRelative
                                                         : DampingRates::kInertial;
  if (a.model == "nol") {
    aero.kind = AeroKind::kNol;
    aero.nol = BuildNolAero(a, get);
    return aero;
  }
  aero.kind = AeroKind::kConstant;
  ConstantAero<T>& c = aero.constant;
  c.reference_area_m2 = get("aero.reference_area_m2", a.reference_area_m2);
  const T d = get("aero.reference_length_m", a.reference_length_m);
  const auto length = [&](std::string_view path, const std::optional<double>& v) {
    return v ? get(path, *v) : d;
  };
  c.reference_length_m = Vec3<T>(length("aero.roll_reference_length_m", a.roll_reference_length_m),
                                 length("aero.pitch_reference_length_m", a.pitch_reference_length_m),
                                 length("aero.yaw_reference_length_m", a.yaw_reference_length_m));
  c.drag_coefficient = get("aero.drag_coefficient", a.drag_coefficient);
  c.axial_force_coefficient = get("aero.axial_force_coefficient", a.axial_force_coefficient);
  c.normal_force_slope_per_rad = get("aero.normal_force_slope_per_rad", a.normal_force_slope_per_rad);
  c.pitching_moment_slope_per_rad =
      get("aero.pitching_moment_slope_per_rad", a.pitching_moment_slope_per_rad);
  c.roll_moment_coefficient = get("aero.roll_moment_coefficient", a.roll_moment_coefficient);
  if (a.pitching_moment_coefficient) {
    c.pitching_moment_coefficient =
        get("aero.pitching_moment_coefficient", *a.pitching_moment_coefficient);
  }
  c.damping_per_rad = Vec3<T>(get("aero.roll_damping_per_rad", a.roll_damping_per_rad),
                              get("aero.pitch_damping_per_rad", a.pitch_damping_per_rad),
                              get("aero.yaw_damping_per_rad", a.yaw_damping_per_rad));
  c.damping_rates = a.damping_rates == "air_relative" ? DampingRates::kAirRelative
                                                      : DampingRates::kInertial;
  c.minimum_airspeed_mps = a.minimum_airspeed_mps;
  return aero;
}

/// Motor k (0-based) of the problem: its "motor[k+1].<key>" paths may carry derivatives.
template <typename T>
Motor<T> BuildMotor(const MotorSpec& m, std::size_t k, ScalarSource<T>& get) {
  const std::string prefix = "motor[" + std::to_string(k + 1) + "].";
  const auto g = [&](const char* key, double value) { return get(prefix + key, value); };
  Motor<T> motor;
  motor.curve = {m.time_s, m.thrust_n};
  motor.ignition_time_s = g("ignition_time_s", m.ignition_time_s);
  motor.thrust_scale = g("thrust_scale", m.thrust_scale);
  motor.propellant_mass_kg = g("propellant_mass_kg", m.propellant_mass_kg.value_or(0.0));
  if (m.exhaust_velocity_mps) {
    motor.exhaust_velocity_mps = g("exhaust_velocity_mps", *m.exhaust_velocity_mps);
  }
  motor.nozzle_exit_area_m2 = m.nozzle_exit_area_m2;
  motor.vacuum_thrust = m.vacuum_thrust;
  motor.nozzle_station_m = g("nozzle_station_m", m.nozzle_station_m);
  const double propellant_station = m.propellant_station_m.value_or(m.nozzle_station_m);
  motor.propellant_station_m = g("propellant_station_m", propellant_station);
  motor.misalignment_y_rad = g("misalignment_y_deg", m.misalignment_y_deg) * T(units::kDegToRad);
  motor.misalignment_z_rad = g("misalignment_z_deg", m.misalignment_z_deg) * T(units::kDegToRad);
  motor.offset_y_m = g("offset_y_m", m.offset_y_m);
  motor.offset_z_m = g("offset_z_m", m.offset_z_m);
  motor.case_mass_kg = g("case_mass_kg", m.case_mass_kg);
  motor.case_station_m = g("case_station_m", m.case_station_m.value_or(propellant_station));
  motor.case_inertia_axial_kgm2 = g("case_inertia_axial_kgm2", m.case_inertia_axial_kgm2);
  motor.case_inertia_transverse_kgm2 =
      g("case_inertia_transverse_kgm2", m.case_inertia_transverse_kgm2);
  if (m.grain_count > 0) {
    motor.grains = BatesGrains{m.grain_count,          m.grain_density_kgpm3,
                               m.grain_outer_radius_m, m.grain_inner_radius_m,
                               m.grain_height_m,       m.grain_separation_m,
                               m.grain_radial_only};
  }
  PrepareMotor(&motor);
  return motor;
}

/// The dry vehicle and its motors, when the problem has [[motor]] tables.
template <typename T>
Propulsion<T> BuildPropulsion(const ProblemSpec& spec, const MassProperties<T>& dry,
                              ScalarSource<T>& get) {
  Propulsion<T> p;
  if (spec.aero.moment_reference_station_m) {
    p.moment_reference_station_m =
        get("aero.moment_reference_station_m", *spec.aero.moment_reference_station_m);
  }
  if (spec.vehicle.cg_station_m || !spec.motors.empty()) {  // also an unpowered vehicle's CG
    p.dry_station_m = get("vehicle.cg_station_m", spec.vehicle.cg_station_m.value_or(0.0));
  }
  if (spec.motors.empty()) return p;
  p.dry_mass_kg = dry.mass_kg;
  p.dry_inertia_kgm2 = dry.inertia_kgm2;
  for (std::size_t k = 0; k < spec.motors.size(); ++k) {
    p.motors.push_back(BuildMotor(spec.motors[k], k, get));
  }
  return p;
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
  s.model.wind = BuildWind(spec.wind);
  s.model.mass.mass_kg = get("vehicle.mass_kg", spec.vehicle.mass_kg);
  s.model.mass.inertia_kgm2 = Vec3<T>(get("vehicle.inertia_x_kgm2", spec.vehicle.inertia_x_kgm2),
                                      get("vehicle.inertia_y_kgm2", spec.vehicle.inertia_y_kgm2),
                                      get("vehicle.inertia_z_kgm2", spec.vehicle.inertia_z_kgm2));
  s.model.aero = BuildAero(spec.aero, get);
  s.model.propulsion = BuildPropulsion(spec, s.model.mass, get);
  s.model.body_axes = spec.dynamics.body_axes == "nonrolling" ? BodyAxes::kNonrolling
                                                              : BodyAxes::kRolling;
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
