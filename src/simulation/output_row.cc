#include "sixdof/simulation/output_row.h"

#include <cmath>
#include <limits>

#include "sixdof/core/scalar.h"
#include "sixdof/core/units.h"
#include "sixdof/dynamics/dynamics.h"
#include "sixdof/math/rotation.h"

namespace sixdof {

const std::array<std::string_view, kNumOutputColumns>& OutputColumnNames() {
  static const std::array<std::string_view, kNumOutputColumns> names = {
      "time_s", "altitude_m", "latitude_deg", "longitude_deg",
      "velocity_north_mps", "velocity_east_mps", "velocity_down_mps", "speed_earth_mps",
      "airspeed_mps", "mach", "dynamic_pressure_pa", "flight_path_angle_deg", "azimuth_deg",
      "total_aoa_deg", "aoa_deg", "sideslip_deg", "aero_roll_deg",
      "roll_deg", "pitch_deg", "yaw_deg", "p_radps", "q_radps", "r_radps",
      "position_eci_x_m", "position_eci_y_m", "position_eci_z_m",
      "velocity_eci_x_mps", "velocity_eci_y_mps", "velocity_eci_z_mps",
      "force_body_x_n", "force_body_y_n", "force_body_z_n",
      "moment_body_x_nm", "moment_body_y_nm", "moment_body_z_nm",
      "roll_nonrolling_deg", "density_kgpm3", "pressure_pa", "temperature_k",
      "speed_of_sound_mps", "gravity_mps2", "aero_roll_rate_radps", "range_longitudinal_m",
      "range_latitudinal_m", "step_s", "north_m", "east_m", "up_m", "downrange_m",
      "crossrange_m", "ground_range_m", "thrust_n", "mass_kg", "cg_station_m",
      "inertia_x_kgm2", "inertia_y_kgm2", "inertia_z_kgm2", "stage"};
  return names;
}

int FindOutputColumn(std::string_view name) {
  const auto& names = OutputColumnNames();
  for (int i = 0; i < kNumOutputColumns; ++i) {
    if (names[static_cast<std::size_t>(i)] == name) return i;
  }
  return -1;
}

namespace {

/// Eq 34 with (u, v, w) = V_A in the integration frame and F the aerodynamic force. The rate
/// of the plane of the angle of attack grows as 1 / alpha_bar near alpha_bar = 0 (the cross
/// flow v, w passes the axis); below kMinAeroRollAngle the plane is set by round-off and the
/// rate is undefined: NaN, not a number of 1e15.
template <typename T>
T AeroRollRate(const T& mass_kg, const FlightCondition<T>& fc, const AeroLoads<T>& loads,
               const StateVector<T>& y) {
  const Vec3<T>& va = fc.aero.v_air_B;
  const T cross2 = va.y() * va.y() + va.z() * va.z();
  const Vec3<T> f_m = loads.force_B / mass_kg;
  constexpr double kMinAeroRollAngle = 1e-8;  // rad: 1e8 times the round-off of v / V
  const double sin2_min = kMinAeroRollAngle * kMinAeroRollAngle * Value(va.squaredNorm());
  if (!(Value(cross2) > sin2_min)) return T(std::numeric_limits<double>::quiet_NaN());
  return (va.z() * (f_m.y() - y(state_index::kRates + 2) * va.x()) -
          va.y() * (f_m.z() + y(state_index::kRates + 1) * va.x())) / cross2 +
         y(state_index::kRates);
}

/// The launch-relative columns; NaN without a launch point.
template <typename T>
void SetLaunchRelative(const Model<T>& model, const FlightCondition<T>& fc,
                       const LaunchPoint<T>* launch, OutputRow<T>* row) {
  if (launch == nullptr) {
    for (int c = kColLaunchNorth; c <= kColGroundRange; ++c) {
      (*row)[c] = T(std::numeric_limits<double>::quiet_NaN());
    }
    return;
  }
  const LaunchRelativePosition<T> r = CalcLaunchRelative(model.earth, *launch, fc.p_E, fc.geodetic);
  (*row)[kColLaunchNorth] = r.north_m;
  (*row)[kColLaunchEast] = r.east_m;
  (*row)[kColLaunchUp] = r.up_m;
  (*row)[kColDownrange] = r.downrange_m;
  (*row)[kColCrossrange] = r.crossrange_m;
  (*row)[kColGroundRange] = r.ground_range_m;
}

/// Thrust and the mass properties at the sample.
template <typename T>
void SetMassColumns(const Model<T>& model, const T& t, const FlightCondition<T>& fc,
                    OutputRow<T>* row) {
  if (!model.powered()) {
    (*row)[kColThrust] = (*row)[kColCgStation] = T(0.0);
    (*row)[kColMass] = model.mass.mass_kg;
    for (int i = 0; i < 3; ++i) (*row)[kColInertiaX + i] = model.mass.inertia_kgm2(i);
    return;
  }
  const PropulsionState<T> ps = EvaluatePropulsion(model.propulsion, t, fc.air.pressure_pa);
  (*row)[kColThrust] = ps.thrust_n;
  (*row)[kColMass] = ps.mass_kg;
  (*row)[kColCgStation] = ps.cg_station_m;
  for (int i = 0; i < 3; ++i) (*row)[kColInertiaX + i] = ps.inertia_kgm2(i);
}

template <typename T>
OutputRow<T> CalcRow(const Model<T>& vehicle, const TrajectorySample<T>& sample,
                     const LaunchPoint<T>* launch) {
  const Model<T>& model = vehicle.Stage(sample.stage);
  using std::atan2;
  const T deg(units::kRadToDeg);
  FlightCondition<T> fc;
  AeroLoads<T> loads;
  const StateVector<T>& y = sample.state;
  CalcTimeDerivatives(model, sample.time_s, y, &fc, &loads);

  OutputRow<T> row;
  row[kColTime] = sample.time_s;
  row[kColAltitude] = fc.geodetic.altitude_m;
  row[kColLatitude] = fc.geodetic.latitude_rad * deg;
  row[kColLongitude] = fc.geodetic.longitude_rad * deg;
  const Vec3<T>& v = fc.v_earth_N;
  row[kColVelocityNorth] = v.x();
  row[kColVelocityEast] = v.y();
  row[kColVelocityDown] = v.z();
  const T horizontal = SafeHypot(v.x(), v.y());
  row[kColSpeedEarth] = SafeHypot(horizontal, v.z());
  row[kColAirspeed] = fc.aero.airspeed_mps;
  row[kColMach] = fc.aero.mach;
  row[kColDynamicPressure] = fc.aero.dynamic_pressure_pa;
  const bool still = Value(row[kColSpeedEarth]) == 0.0;
  row[kColFlightPathAngle] = still ? T(0.0) : atan2(-v.z(), horizontal) * deg;
  T azimuth = Value(horizontal) == 0.0 ? T(0.0) : atan2(v.y(), v.x()) * deg;
  if (Value(azimuth) < 0.0) azimuth += T(360.0);
  row[kColAzimuth] = azimuth;
  row[kColTotalAoa] = fc.aero.total_aoa_rad * deg;
  row[kColAoa] = fc.aero.alpha_rad * deg;
  row[kColSideslip] = fc.aero.beta_rad * deg;
  row[kColAeroRoll] = fc.aero.aero_roll_rad * deg;

  // Euler angles of the rolling body: R_I,rolling = R_IB RotX(phi')^T (identity for k = 1).
  const T roll_nr = y(state_index::kRollNonrolling);
  const Mat3<T> R_IBody = fc.R_IB * RotX(roll_nr).transpose();
  const Mat3<T> R_NB = (fc.R_IE * fc.R_EN).transpose() * R_IBody;
  const Vec3<T> euler = Euler321FromDcm(R_NB);
  row[kColYaw] = euler(0) * deg;
  row[kColPitch] = euler(1) * deg;
  row[kColRoll] = euler(2) * deg;
  row[kColP] = y(state_index::kRates);
  row[kColQ] = y(state_index::kRates + 1);
  row[kColR] = y(state_index::kRates + 2);
  for (int i = 0; i < 3; ++i) {
    row[kColPositionEciX + i] = y(state_index::kPosition + i);
    row[kColVelocityEciX + i] = y(state_index::kVelocity + i);
    row[kColForceBodyX + i] = loads.force_B(i);
    row[kColMomentBodyX + i] = loads.moment_B(i);
  }
  T roll_nr_deg = roll_nr * deg;  // eq 11: 0 <= phi' < 360
  roll_nr_deg -= T(360.0 * std::floor(Value(roll_nr_deg) / 360.0));
  row[kColRollNonrolling] = roll_nr_deg;
  SetMassColumns(model, sample.time_s, fc, &row);
  row[kColAeroRollRate] = AeroRollRate(row[kColMass], fc, loads, y);
  // Eqs 29-32.
  T tau = fc.geodetic.longitude_rad;
  if (Value(tau) < 0.0) tau += T(2.0 * units::kPi);
  row[kColRangeLongitudinal] = T(model.earth.semi_major_axis_m) * tau;
  row[kColRangeLatitudinal] = T(model.earth.semi_major_axis_m) * fc.geodetic.latitude_rad;
  row[kColDensity] = fc.air.density_kgpm3;
  row[kColPressure] = fc.air.pressure_pa;
  row[kColTemperature] = fc.air.temperature_k;
  row[kColSpeedOfSound] = fc.air.speed_of_sound_mps;
  row[kColGravity] = model.earth.CalcGravity(PositionI(y)).norm();
  row[kColStep] = T(sample.step_s);
  row[kColStage] = T(static_cast<double>(sample.stage + 1));
  SetLaunchRelative(model, fc, launch, &row);
  return row;
}

}  // namespace

template <typename T>
OutputRow<T> CalcOutputRow(const Model<T>& model, const TrajectorySample<T>& sample,
                           const LaunchPoint<T>& launch) {
  return CalcRow(model, sample, &launch);
}

template <typename T>
OutputRow<T> CalcOutputRow(const Model<T>& model, const TrajectorySample<T>& sample) {
  return CalcRow<T>(model, sample, nullptr);
}

template <typename T>
std::vector<OutputRow<T>> CalcOutputRows(const Model<T>& model, const SimulationResult<T>& result) {
  std::vector<OutputRow<T>> rows;
  if (result.samples.empty()) return rows;
  const LaunchPoint<T> launch = CalcLaunchPoint(model, result);
  rows.reserve(result.samples.size());
  for (const TrajectorySample<T>& sample : result.samples) rows.push_back(CalcRow(model, sample, &launch));
  return rows;
}

#define SIXDOF_INSTANTIATE_OUTPUT_ROW(T)                                                        \
  template OutputRow<T> CalcOutputRow<T>(const Model<T>&, const TrajectorySample<T>&,           \
                                         const LaunchPoint<T>&);                                \
  template OutputRow<T> CalcOutputRow<T>(const Model<T>&, const TrajectorySample<T>&);          \
  template std::vector<OutputRow<T>> CalcOutputRows<T>(const Model<T>&, const SimulationResult<T>&);
SIXDOF_INSTANTIATE_OUTPUT_ROW(double)
SIXDOF_INSTANTIATE_OUTPUT_ROW(Jet)

}  // namespace sixdof
