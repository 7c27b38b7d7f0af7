#pragma once
// The report's aerodynamic model (NOLTR 64-225, "Aerodynamic Force and Moment Equations",
// eqs 4-6, and subroutine AERO, Table 3).
//
// Coefficients are given in the aerodynamic data frame A (x_A along the body axis, V_A in the
// x_A-z_A plane) as tables in Mach number M, total angle of attack alpha_bar (deg) and, for
// the roll-dependent ones, the aerodynamic roll angle theta' (deg):
//   f(M, alpha_bar):         C_x, C_xp, C_ldelta, C_lp, C_mq, C_np, C_mdeltaA
//   f(M, alpha_bar, theta'): C_y, C_z, C_l, C_m, C_n
// A table may have fewer leading arguments (a constant, or a function of M only); an absent
// coefficient is zero. Resolved in the integration body frame (eq 6), with theta the roll of
// the integration frame from the plane of alpha_bar (eq 10) and phi' the roll of the rolling
// frame from the non-rolling one (eq 11):
//   C_X = C_x + C_xp pd/2V
//   C_Y = C_y cos(theta) + C_z sin(theta)
//   C_Z = C_z cos(theta) - C_y sin(theta)
//   C_L = C_l + C_ldelta delta + C_lp pd/2V
//   C_M = C_m cos(theta) + C_n sin(theta) + C_np (pd/2V) sin(theta) + C_mq(|alpha|) qd/2V
//         + C_mdeltaA (delta_A cos(phi') - delta_B sin(phi'))
//   C_N = C_n cos(theta) - C_m sin(theta) + C_np (pd/2V) cos(theta) + C_mq(|beta|) rd/2V
//         + C_mdeltaA (delta_B cos(phi') + delta_A sin(phi'))
//   F = Qbar A (C_X, C_Y, C_Z) (eq 4),   M = Qbar A d (C_L, C_M, C_N) (eq 5).
// theta' = theta + phi' folded by the roll symmetry (KY(11)): modulo 90, 180 or 360 deg.
//
// Listing note: AERO's OCR text multiplies C_xp, C_lp and C_np by Y(133) (= C_y); eq 6 and the
// Y-array map (Y(153) = pd/2V, set just above from C(7) d / 2 V_A) show Y(153) is meant. The
// equations govern.

#include <array>
#include <memory>
#include <vector>

#include "sixdof/core/eigen_types.h"
#include "sixdof/math/table.h"

namespace sixdof {

/// The coefficients, in the report's MEMTAB order (KY(21)-KY(32)).
enum NolCoefficient : int {
  kNolCx, kNolCxp, kNolCy, kNolCz, kNolCl, kNolCldelta, kNolClp, kNolCm, kNolCn, kNolCmq,
  kNolCnp, kNolCmdeltaA,
  kNumNolCoefficients
};

/// Problem-file name of each coefficient ("cx", "cxp", "cy", ...).
const char* NolCoefficientName(int coefficient);
/// Whether the coefficient may depend on the roll angle theta' (third argument).
bool NolCoefficientIsRollDependent(int coefficient);

/// Roll symmetry of the roll-dependent data (KY(11) = 1, 2, 3).
enum class RollSymmetry { k90 = 1, k180 = 2, k360 = 3 };

/// theta' from the roll angle (rad) of the rolling frame relative to the alpha_bar plane,
/// folded by the symmetry; in degrees in [0, period). A derivative passes through unchanged
/// (the fold is a shift by a multiple of the period).
template <typename T>
T FoldAeroRollDeg(const T& roll_rad, RollSymmetry symmetry);

/// A change of one tabulated value, for fitting single table values ("aero.cx.values[k]"):
/// `weight` is a linear table on the coefficient's grid that is 1 at the node and 0 at every
/// other node, i.e. the node's interpolation weight. A linear interpolant is linear in its node
/// values, so table + delta * weight is exactly the table with that value changed by delta, and
/// a T delta carries the derivative with respect to the value.
template <typename T>
struct NolNodeDelta {
  std::shared_ptr<const Table> weight;
  T delta = T(0.0);
};

/// One coefficient: a table (its first 0-3 arguments of (M, alpha_bar, theta')) plus any node
/// deltas, times a scale. The scale (default 1) lets an identification fit a whole table's
/// level.
template <typename T>
struct NolCoefficientData {
  std::shared_ptr<const Table> table;  ///< null: the coefficient is `constant`
  T constant = T(0.0);
  T scale = T(1.0);
  std::vector<NolNodeDelta<T>> node_deltas;  ///< only with a linear `table`
  bool present() const { return table != nullptr || constant != T(0.0); }
};

template <typename T>
struct NolAero {
  T reference_area_m2 = T(0.0);    ///< A
  T reference_length_m = T(0.0);   ///< d
  T fin_cant_rad = T(0.0);         ///< delta (per rad with C_ldelta per rad)
  /// C_X += cxdelta2 delta^2: the axial force of the canted fins, each at incidence delta with
  /// normal force N_f, tilted by delta (N_f sin delta ~ C_N_alpha,fin delta^2). Not in the report
  /// (0 there): the drag cost of cant that a fin-cant design trades against the spin.
  T cxdelta2 = T(0.0);
  T asymmetry_a_rad = T(0.0);      ///< delta_A, pitch plane of the rolling frame
  T asymmetry_b_rad = T(0.0);      ///< delta_B, yaw plane
  RollSymmetry roll_symmetry = RollSymmetry::k360;
  std::array<NolCoefficientData<T>, kNumNolCoefficients> coefficients;
  double minimum_airspeed_mps = 0.1524;  ///< floor of V_A in the rate normalization
};

}  // namespace sixdof
