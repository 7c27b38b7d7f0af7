#include "sixdof/vehicle/aero_model.h"

#include "sixdof/core/scalar.h"
#include "vehicle/nol_loads.h"

namespace sixdof {
namespace {

/// Constant coefficients, with (u, v, w) = V_A in body axes and V = |V_A|:
///   F   = q S [ -C_D (u, v, w)/V + C_X e_x - C_N_alpha (0, v, w)/V ]
///   M_x = q S l_x [ C_l0 + C_lp p l_x / (2V') ]
///   M_y = q S l_y [ C_m_alpha w/V + C_mq q l_y / (2V') + C_m0 cos phi' ]
///   M_z = q S l_z [ -C_m_alpha v/V + C_nr r l_z / (2V') + C_m0 sin phi' ]
/// V' = max(V, minimum airspeed) normalizes the rates; (v, w)/V are sin(alpha_bar) resolved
/// in the crossflow plane (alpha and beta for small angles); C_m0 is fixed in the body's x-z
/// plane, phi' = 0 in the rolling frame.
template <typename T>
AeroLoads<T> CalcConstantLoads(const ConstantAero<T>& c, const AeroInput<T>& in) {
  AeroLoads<T> loads;
  const T qs = in.dynamic_pressure_pa * c.reference_area_m2;
  if (Value(in.airspeed_mps) > 0.0) {
    const Vec3<T> direction = in.v_air_B / in.airspeed_mps;
    loads.force_B = -qs * c.drag_coefficient * direction;
    loads.force_B.y() -= qs * c.normal_force_slope_per_rad * direction.y();
    loads.force_B.z() -= qs * c.normal_force_slope_per_rad * direction.z();
    loads.moment_B.y() = qs * c.reference_length_m(1) * c.pitching_moment_slope_per_rad * direction.z();
    loads.moment_B.z() = -qs * c.reference_length_m(2) * c.pitching_moment_slope_per_rad * direction.y();
  }
  loads.force_B.x() += qs * c.axial_force_coefficient;
  loads.moment_B.x() = qs * c.reference_length_m(0) * c.roll_moment_coefficient;
  if (Value(c.pitching_moment_coefficient) != 0.0) {
    using std::cos;
    using std::sin;
    const T& roll = in.roll_nonrolling_rad;
    loads.moment_B.y() += qs * c.reference_length_m(1) * c.pitching_moment_coefficient * cos(roll);
    loads.moment_B.z() += qs * c.reference_length_m(2) * c.pitching_moment_coefficient * sin(roll);
  }
  const T v = Value(in.airspeed_mps) > c.minimum_airspeed_mps ? in.airspeed_mps
                                                              : T(c.minimum_airspeed_mps);
  const Vec3<T>& w = c.damping_rates == DampingRates::kInertial ? in.w_B : in.w_air_B;
  for (int i = 0; i < 3; ++i) {
    const T l = c.reference_length_m(i);
    loads.moment_B(i) += qs * l * c.damping_per_rad(i) * w(i) * l / (T(2.0) * v);
  }
  return loads;
}

}  // namespace

template <typename T>
AeroLoads<T> CalcAeroLoads(const AeroModel<T>& model, const AeroInput<T>& in) {
  switch (model.kind) {
    case AeroKind::kConstant:
      return CalcConstantLoads(model.constant, in);
    case AeroKind::kNol:
      return CalcNolLoads(model.nol, in,
                          model.damping_rates == DampingRates::kInertial ? in.w_B : in.w_air_B);
  }
  return AeroLoads<T>{};
}

template AeroLoads<double> CalcAeroLoads<double>(const AeroModel<double>&, const AeroInput<double>&);
template AeroLoads<Jet> CalcAeroLoads<Jet>(const AeroModel<Jet>&, const AeroInput<Jet>&);

}  // namespace sixdof
