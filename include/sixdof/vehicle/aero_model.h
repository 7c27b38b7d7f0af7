#pragma once
// The aerodynamic model interface: loads from the flight condition. The dynamics sees only
// CalcAeroLoads; each model is a struct of coefficients (T where a coefficient may be a
// design or identification parameter, double for tabulated data).
//
// Models:
//   kConstant  constant coefficients: drag along -V_A, axial force along x_B, linear normal
//              force and pitching moment in the crossflow direction, a constant rolling
//              moment, and rate damping per axis with its own reference length (enough for
//              the NESC cases and for linear-theory studies).
//   kNol       the report's table model, eq 6 (vehicle/nol_aero.h).

#include <optional>

#include "sixdof/core/eigen_types.h"
#include "sixdof/vehicle/nol_aero.h"

namespace sixdof {

/// Which angular rate the rate-damping terms see.
enum class DampingRates {
  kInertial,     ///< the report's p, q, r (eq 6)
  kAirRelative,  ///< p, q, r minus the rotation of the co-rotating air mass
};

/// What an aerodynamic model may depend on; computed by dynamics/flight_condition.h.
template <typename T>
struct AeroInput {
  T dynamic_pressure_pa;
  T airspeed_mps;       ///< V_A (eq 18)
  T mach;               ///< eq 19
  Vec3<T> v_air_B;      ///< V_A components in the integration body frame (eq 17)
  T alpha_rad;          ///< eq 7
  T beta_rad;           ///< eq 8
  T total_aoa_rad;      ///< alpha_bar, eq 9
  T aero_roll_rad;      ///< phi, eq 10, in the integration frame
  T roll_nonrolling_rad;  ///< phi', eq 11
  Vec3<T> w_B;          ///< body rates relative to inertial space, integration frame
  Vec3<T> w_air_B;      ///< body rates relative to the air mass
};

template <typename T>
struct AeroLoads {
  Vec3<T> force_B = Vec3<T>::Zero();   ///< F_x, F_y, F_z (N), eq 4
  Vec3<T> moment_B = Vec3<T>::Zero();  ///< M_x, M_y, M_z (N m) about the CM, eq 5
};

template <typename T>
struct ConstantAero {
  T reference_area_m2 = T(0.0);
  Vec3<T> reference_length_m = Vec3<T>::Zero();  ///< roll, pitch, yaw arms
  T drag_coefficient = T(0.0);
  T axial_force_coefficient = T(0.0);
  T normal_force_slope_per_rad = T(0.0);     ///< C_N_alpha
  T pitching_moment_slope_per_rad = T(0.0);  ///< C_m_alpha
  T roll_moment_coefficient = T(0.0);        ///< C_l0
  /// C_m0: a pitching moment fixed in the body (a configurational asymmetry), in the
  /// body's x-z plane (rotated by phi' into the non-rolling frame).
  T pitching_moment_coefficient = T(0.0);
  Vec3<T> damping_per_rad = Vec3<T>::Zero();     ///< C_lp, C_mq, C_nr
  DampingRates damping_rates = DampingRates::kInertial;
  double minimum_airspeed_mps = 0.1524;
};

enum class AeroKind { kConstant, kNol };

template <typename T>
struct AeroModel {
  AeroKind kind = AeroKind::kConstant;
  ConstantAero<T> constant;
  NolAero<T> nol;
  DampingRates damping_rates = DampingRates::kInertial;  ///< for kNol (kConstant has its own)
  /// Option c of the report: above this altitude (m) forces and moments are zero (A_H).
  std::optional<double> force_free_above_m;
};

/// Which aerodynamic angles of AeroInput a model reads (bits; the others need not be computed).
enum AeroAngleNeeds : unsigned {
  kNoAeroAngles = 0,
  kNeedsTotalAoa = 1,   ///< alpha_bar (eq 9)
  kNeedsAeroRoll = 2,   ///< phi (eq 10)
  kNeedsAlphaBeta = 4,  ///< alpha and beta (eqs 7, 8)
  kAllAeroAngles = 7,
};

/// The angles the model reads: the constant model none; the table model alpha_bar for a table
/// with an alpha_bar axis, phi for one with a theta' axis, alpha and beta for a C_mq table with
/// an alpha_bar axis (read at |alpha| and |beta|).
template <typename T>
unsigned NeededAeroAngles(const AeroModel<T>& model) {
  if (model.kind == AeroKind::kConstant) return kNoAeroAngles;
  unsigned needs = kNoAeroAngles;
  for (int c = 0; c < kNumNolCoefficients; ++c) {
    const Table* table = model.nol.coefficients[static_cast<std::size_t>(c)].table.get();
    const int dimension = table != nullptr ? table->dimension() : 0;
    if (dimension >= 2) needs |= c == kNolCmq ? kNeedsAlphaBeta : kNeedsTotalAoa;
    if (dimension >= 3) needs |= kNeedsAeroRoll;
  }
  return needs;
}

/// Aerodynamic force and moment in the integration body frame.
template <typename T>
AeroLoads<T> CalcAeroLoads(const AeroModel<T>& model, const AeroInput<T>& in);

}  // namespace sixdof
