#pragma once
// The functional calculations of the report: everything the aerodynamic model and the
// outputs need, from the integrated variables (eqs 7-10, 13-21, 33).

#include "sixdof/dynamics/state.h"
#include "sixdof/dynamics/vehicle_model.h"

namespace sixdof {

template <typename T>
struct FlightCondition {
  Mat3<T> R_IB;              ///< body (integration frame) to inertial
  Mat3<T> R_IE;              ///< Earth-fixed to inertial at this time (eq 33)
  Vec3<T> p_E;               ///< Earth-fixed position
  GeodeticPosition<T> geodetic;
  Mat3<T> R_EN;              ///< local NED to Earth-fixed
  Vec3<T> v_earth_N;         ///< velocity relative to the Earth, NED (eq 13)
  Vec3<T> wind_N;            ///< wind, NED
  AirProperties<T> air;      ///< with the density deviation (eq 21)
  AeroInput<T> aero;         ///< air data and aerodynamic angles
};

/// How much of the flight condition to compute.
enum class ConditionDetail {
  kDynamics,  ///< what the equations of motion need: latitude/longitude left at zero, R_EN and
              ///< v_earth_N too unless there is wind, the height from one Bowring pass
              ///< (EarthModel::VerticalDetail), and the aerodynamic angles only if the
              ///< aerodynamic model uses them
  kFull,      ///< everything (outputs, events)
};

/// Computes the flight condition at time t and state y.
template <typename T>
FlightCondition<T> CalcFlightCondition(const Model<T>& model, const T& t, const StateVector<T>& y,
                                       ConditionDetail detail = ConditionDetail::kFull);

/// Aerodynamic angles of eqs 7-10 from V_A in body axes (u, v, w), with the report's
/// quadrant rules: alpha, beta in (-pi, pi]; alpha_bar in [0, pi]; phi in [0, 2 pi). The
/// degenerate cases (v = w = 0, or V_A = 0) give phi = 0 (and alpha = beta = 0 for V_A = 0).
template <typename T>
void CalcAeroAngles(const Vec3<T>& v_air_B, AeroInput<T>* out);

/// The same for the angles in `needs` (AeroAngleNeeds bits); the others are set to zero.
template <typename T>
void CalcAeroAngles(const Vec3<T>& v_air_B, unsigned needs, AeroInput<T>* out);

}  // namespace sixdof
