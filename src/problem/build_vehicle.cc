#include "problem/build_vehicle.h"

#include <optional>
#include <string>
#include <utility>

#include "sixdof/core/units.h"
#include "sixdof/vehicle/staging.h"

namespace sixdof {
namespace {

Interpolation InterpolationOf(const TableSpec& t) {
  return t.interpolation == "monotone_cubic" ? Interpolation::kMonotoneCubic : Interpolation::kLinear;
}

template <typename T>
NolAero<T> BuildNolAero(const AeroSpec& a, ScalarSource<T>& get, const std::string& at) {
  NolAero<T> m;
  m.reference_area_m2 = get(at + "aero.reference_area_m2", a.reference_area_m2);
  m.reference_length_m = get(at + "aero.reference_length_m", a.reference_length_m);
  m.fin_cant_rad = get(at + "aero.fin_cant_deg", a.fin_cant_deg) * T(units::kDegToRad);
  m.cxdelta2 = get(at + "aero.cxdelta2_per_rad2", a.cxdelta2_per_rad2);
  m.asymmetry_a_rad = get(at + "aero.asymmetry_a_deg", a.asymmetry_a_deg) * T(units::kDegToRad);
  m.asymmetry_b_rad = get(at + "aero.asymmetry_b_deg", a.asymmetry_b_deg) * T(units::kDegToRad);
  m.roll_symmetry = a.roll_symmetry_deg == 90    ? RollSymmetry::k90
                    : a.roll_symmetry_deg == 180 ? RollSymmetry::k180
                                                 : RollSymmetry::k360;
  m.minimum_airspeed_mps = a.minimum_airspeed_mps;
  for (int c = 0; c < kNumNolCoefficients; ++c) {
    const auto it = a.tables.find(NolCoefficientName(c));
    if (it == a.tables.end()) continue;
    const TableSpec& t = it->second;
    const std::string path = at + "aero." + NolCoefficientName(c);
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

/// Paths prefixed `at` ("" or "upper_stage[j].").
template <typename T>
AeroModel<T> BuildAero(const AeroSpec& a, ScalarSource<T>& get, const std::string& at) {
  AeroModel<T> aero;
  aero.force_free_above_m = a.force_free_above_m;
  aero.damping_rates = a.damping_rates == "air_relative" ? DampingRates::kAirRelative
                                                         : DampingRates::kInertial;
  if (a.model == "nol") {
    aero.kind = AeroKind::kNol;
    aero.nol = BuildNolAero(a, get, at);
    return aero;
  }
  aero.kind = AeroKind::kConstant;
  ConstantAero<T>& c = aero.constant;
  c.reference_area_m2 = get(at + "aero.reference_area_m2", a.reference_area_m2);
  const T d = get(at + "aero.reference_length_m", a.reference_length_m);
  const auto length = [&](const std::string& path, const std::optional<double>& v) {
    return v ? get(path, *v) : d;
  };
  c.reference_length_m = Vec3<T>(length(at + "aero.roll_reference_length_m", a.roll_reference_length_m),
                                 length(at + "aero.pitch_reference_length_m", a.pitch_reference_length_m),
                                 length(at + "aero.yaw_reference_length_m", a.yaw_reference_length_m));
  c.drag_coefficient = get(at + "aero.drag_coefficient", a.drag_coefficient);
  c.axial_force_coefficient = get(at + "aero.axial_force_coefficient", a.axial_force_coefficient);
  c.normal_force_slope_per_rad = get(at + "aero.normal_force_slope_per_rad", a.normal_force_slope_per_rad);
  c.pitching_moment_slope_per_rad =
      get(at + "aero.pitching_moment_slope_per_rad", a.pitching_moment_slope_per_rad);
  c.roll_moment_coefficient = get(at + "aero.roll_moment_coefficient", a.roll_moment_coefficient);
  if (a.pitching_moment_coefficient) {
    c.pitching_moment_coefficient =
        get(at + "aero.pitching_moment_coefficient", *a.pitching_moment_coefficient);
  }
  c.damping_per_rad = Vec3<T>(get(at + "aero.roll_damping_per_rad", a.roll_damping_per_rad),
                              get(at + "aero.pitch_damping_per_rad", a.pitch_damping_per_rad),
                              get(at + "aero.yaw_damping_per_rad", a.yaw_damping_per_rad));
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
  // An upper stage's motor ignites after its separation (ScheduleStages).
  if (m.stage.value_or(1) == 1) motor.ignition_time_s = g("ignition_time_s", m.ignition_time_s);
  motor.thrust_scale = g("thrust_scale", m.thrust_scale);
  if (m.burn_time_s && !m.time_s.empty()) {
    motor.time_scale = g("burn_time_s", *m.burn_time_s) / m.time_s.back();
  }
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

/// Every motor of the problem (file order) and the separation times: an upper stage's motors
/// ignite ignition_delay_s after the separation that starts their stage.
template <typename T>
struct MotorSet {
  std::vector<Motor<T>> motors;
  std::vector<int> stage;  ///< 1-based, per motor
  std::vector<T> separation_times_s;
};

template <typename T>
MotorSet<T> BuildMotors(const ProblemSpec& spec, ScalarSource<T>& get) {
  MotorSet<T> set;
  std::vector<T> delay;
  for (std::size_t k = 0; k < spec.motors.size(); ++k) {
    const MotorSpec& m = spec.motors[k];
    set.motors.push_back(BuildMotor(m, k, get));
    set.stage.push_back(m.stage.value_or(1));
    const std::string path = "motor[" + std::to_string(k + 1) + "].ignition_delay_s";
    delay.push_back(m.ignition_delay_s ? get(path, *m.ignition_delay_s) : T(0.0));
  }
  std::vector<SeparationRule<T>> rules;
  for (std::size_t j = 0; j < spec.upper_stages.size(); ++j) {
    const UpperStageSpec& u = spec.upper_stages[j];
    const std::string at = "upper_stage[" + std::to_string(j + 1) + "].";
    SeparationRule<T> rule;
    if (u.separation_time_s) rule.time_s = get(at + "separation_time_s", *u.separation_time_s);
    if (u.separation_delay_s) rule.delay_s = get(at + "separation_delay_s", *u.separation_delay_s);
    rules.push_back(std::move(rule));
  }
  set.separation_times_s = ScheduleStages(rules, set.stage, delay, &set.motors).separation_times_s;
  return set;
}

/// Stage `stage` (1-based) from its [vehicle] and [aero] (paths prefixed `at`): the constant
/// mass properties, the aerodynamics, and the dry vehicle with the motors it carries (those of
/// its stage and above).
template <typename T>
void BuildStage(const VehicleSpec& v, const AeroSpec& a, const std::string& at, int stage,
                const MotorSet<T>& set, ScalarSource<T>& get, Model<T>* model) {
  model->mass.mass_kg = get(at + "vehicle.mass_kg", v.mass_kg);
  model->mass.inertia_kgm2 = Vec3<T>(get(at + "vehicle.inertia_x_kgm2", v.inertia_x_kgm2),
                                     get(at + "vehicle.inertia_y_kgm2", v.inertia_y_kgm2),
                                     get(at + "vehicle.inertia_z_kgm2", v.inertia_z_kgm2));
  model->aero = BuildAero(a, get, at);
  Propulsion<T>& p = model->propulsion;
  p = Propulsion<T>{};
  if (a.moment_reference_station_m) {
    p.moment_reference_station_m =
        get(at + "aero.moment_reference_station_m", *a.moment_reference_station_m);
  }
  if (v.cg_station_m || !set.motors.empty()) {  // also an unpowered vehicle's CG
    p.dry_station_m = get(at + "vehicle.cg_station_m", v.cg_station_m.value_or(0.0));
  }
  p.dry_mass_kg = model->mass.mass_kg;
  p.dry_inertia_kgm2 = model->mass.inertia_kgm2;
  for (std::size_t i = 0; i < set.motors.size(); ++i) {
    if (set.stage[i] >= stage) p.motors.push_back(set.motors[i]);
  }
}

}  // namespace

template <typename T>
void BuildVehicle(const ProblemSpec& spec, ScalarSource<T>& get, Model<T>* model) {
  const MotorSet<T> set = BuildMotors(spec, get);
  BuildStage(spec.vehicle, spec.aero, "", 1, set, get, model);
  model->upper_stages.clear();
  model->separation_times_s = set.separation_times_s;
  for (std::size_t j = 0; j < spec.upper_stages.size(); ++j) {
    Model<T> upper = *model;  // the environment and body axes
    upper.separation_times_s.clear();
    upper.launcher = Launcher<T>{};
    const UpperStageSpec& u = spec.upper_stages[j];
    BuildStage(u.vehicle, u.aero, "upper_stage[" + std::to_string(j + 1) + "].",
               static_cast<int>(j) + 2, set, get, &upper);
    model->upper_stages.push_back(std::move(upper));
  }
}

template void BuildVehicle<double>(const ProblemSpec&, ScalarSource<double>&, Model<double>*);
template void BuildVehicle<Jet>(const ProblemSpec&, ScalarSource<Jet>&, Model<Jet>*);

}  // namespace sixdof
