#include "sixdof/vehicle/nol_aero.h"

#include <array>
#include <cmath>

#include "sixdof/core/scalar.h"
#include "sixdof/core/units.h"
#include "math/table_arguments.h"
#include "vehicle/nol_loads.h"

namespace sixdof {
namespace {

constexpr const char* kNames[kNumNolCoefficients] = {"cx", "cxp", "cy", "cz", "cl", "cldelta",
                                                     "clp", "cm", "cn", "cmq", "cnp", "cmdeltaa"};

bool IsExactlyZero(double x) { return x == 0.0; }
bool IsExactlyZero(const Jet& x) { return x.a == 0.0 && x.v.isZero(0.0); }

/// Value of one coefficient at the shared arguments (M, alpha_bar_deg, theta'_deg), using as
/// many leading arguments as its table has; tables on one grid share the cell searches.
template <typename T>
T Lookup(const NolCoefficientData<T>& c, TableArguments<T, 3>& args) {
  if (c.table == nullptr) return c.constant * c.scale;
  T value = args.Evaluate(*c.table);
  for (const NolNodeDelta<T>& node : c.node_deltas) value += node.delta * args.Evaluate(*node.weight);
  return value * c.scale;
}

}  // namespace

const char* NolCoefficientName(int coefficient) { return kNames[coefficient]; }

bool NolCoefficientIsRollDependent(int coefficient) {
  return coefficient == kNolCy || coefficient == kNolCz || coefficient == kNolCl ||
         coefficient == kNolCm || coefficient == kNolCn;
}

template <typename T>
T FoldAeroRollDeg(const T& roll_rad, RollSymmetry symmetry) {
  const double period = symmetry == RollSymmetry::k90 ? 90.0 : (symmetry == RollSymmetry::k180 ? 180.0 : 360.0);
  const T deg = roll_rad * T(units::kRadToDeg);
  // AMOD of the listing, made non-negative (phi' may be negative with a negative spin):
  // theta' = deg - period * floor(deg / period). Not differentiable at the fold, where the
  // tabulated data are equal on both sides by the symmetry.
  return deg - T(period * std::floor(Value(deg) / period));
}

template <typename T>
AeroLoads<T> CalcNolLoads(const NolAero<T>& m, const AeroInput<T>& in, const Vec3<T>& w) {
  using std::abs;
  using std::cos;
  using std::sin;
  AeroLoads<T> loads;
  const auto& c = m.coefficients;
  const T deg(units::kRadToDeg);
  const T aoa_deg = in.total_aoa_rad * deg;
  // sin and cos of theta (eq 10) from the crossflow; theta = 0 without crossflow.
  const T cross = SafeHypot(in.v_air_B.y(), in.v_air_B.z());
  const bool no_crossflow = Value(cross) == 0.0;
  const T s_theta = no_crossflow ? T(0.0) : in.v_air_B.y() / cross;
  const T c_theta = no_crossflow ? T(1.0) : in.v_air_B.z() / cross;
  const T roll_deg = FoldAeroRollDeg(in.aero_roll_rad + in.roll_nonrolling_rad, m.roll_symmetry);

  const T v = Value(in.airspeed_mps) > m.minimum_airspeed_mps ? in.airspeed_mps
                                                             : T(m.minimum_airspeed_mps);
  const T k = m.reference_length_m / (T(2.0) * v);
  const T p_hat = w.x() * k, q_hat = w.y() * k, r_hat = w.z() * k;  // pd/2V, qd/2V, rd/2V

  const std::array<T, 3> x = {in.mach, aoa_deg, roll_deg};
  TableArguments<T, 3> args(x);
  const T cx = Lookup(c[kNolCx], args);
  const T cxp = Lookup(c[kNolCxp], args);
  const T cy = Lookup(c[kNolCy], args);
  const T cz = Lookup(c[kNolCz], args);
  const T cl = Lookup(c[kNolCl], args);
  const T cldelta = Lookup(c[kNolCldelta], args);
  const T clp = Lookup(c[kNolClp], args);
  const T cm = Lookup(c[kNolCm], args);
  const T cn = Lookup(c[kNolCn], args);
  const T cnp = Lookup(c[kNolCnp], args);
  const T cmda = Lookup(c[kNolCmdeltaA], args);
  // C_mq at |alpha| in C_M and at |beta| in C_N (the report's rule below eq 6).
  T cmq_pitch = c[kNolCmq].constant * c[kNolCmq].scale, cmq_yaw = cmq_pitch;
  if (c[kNolCmq].table != nullptr) {
    const std::array<T, 3> x_pitch = {in.mach, T(abs(in.alpha_rad) * deg), roll_deg};
    const std::array<T, 3> x_yaw = {in.mach, T(abs(in.beta_rad) * deg), roll_deg};
    TableArguments<T, 3> pitch(x_pitch), yaw(x_yaw);
    cmq_pitch = Lookup(c[kNolCmq], pitch);
    cmq_yaw = Lookup(c[kNolCmq], yaw);
  }

  // sin and cos of phi' only where the asymmetry terms use them (exactly 0 otherwise).
  const bool asymmetric = !IsExactlyZero(m.asymmetry_a_rad) || !IsExactlyZero(m.asymmetry_b_rad);
  const T s_nr = asymmetric ? T(sin(in.roll_nonrolling_rad)) : T(0.0);
  const T c_nr = asymmetric ? T(cos(in.roll_nonrolling_rad)) : T(0.0);
  const T coeff_x = cx + cxp * p_hat + m.cxdelta2 * m.fin_cant_rad * m.fin_cant_rad;
  const T coeff_y = cy * c_theta + cz * s_theta;
  const T coeff_z = cz * c_theta - cy * s_theta;
  const T coeff_l = cl + cldelta * m.fin_cant_rad + clp * p_hat;
  const T coeff_m = cm * c_theta + cn * s_theta + cnp * p_hat * s_theta + cmq_pitch * q_hat +
                    cmda * (m.asymmetry_a_rad * c_nr - m.asymmetry_b_rad * s_nr);
  const T coeff_n = cn * c_theta - cm * s_theta + cnp * p_hat * c_theta + cmq_yaw * r_hat +
                    cmda * (m.asymmetry_b_rad * c_nr + m.asymmetry_a_rad * s_nr);
  const T qa = in.dynamic_pressure_pa * m.reference_area_m2;
  loads.force_B = Vec3<T>(coeff_x, coeff_y, coeff_z) * qa;
  loads.moment_B = Vec3<T>(coeff_l, coeff_m, coeff_n) * (qa * m.reference_length_m);
  return loads;
}

template double FoldAeroRollDeg<double>(const double&, RollSymmetry);
template Jet FoldAeroRollDeg<Jet>(const Jet&, RollSymmetry);
template AeroLoads<double> CalcNolLoads<double>(const NolAero<double>&, const AeroInput<double>&,
                                                const Vec3<double>&);
template AeroLoads<Jet> CalcNolLoads<Jet>(const NolAero<Jet>&, const AeroInput<Jet>&, const Vec3<Jet>&);

}  // namespace sixdof
