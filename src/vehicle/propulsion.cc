#include "sixdof/vehicle/propulsion.h"

#include <numbers>

#include "sixdof/core/scalar.h"

namespace sixdof {
namespace {

/// Sums over the motors of one instant, taken about the dry station x_ref (so that one pass
/// over the motors, which allocates nothing, gives every term; each motor is evaluated once).
/// a = x - x_ref for a mass, n = x_nozzle - x_ref for a nozzle.
template <typename T>
struct MotorSums {
  T mass;             ///< sum (m_case + m_p)
  T mass_flow;        ///< sum mdot
  T first_moment;     ///< sum m a
  T second_moment;    ///< sum m a^2
  T inertia_axial;    ///< sum (I_case,a + I_p,a)
  T inertia_transverse;  ///< sum (I_case,t + I_p,t)
  T inertia_axial_rate;  ///< sum dI_p,a/dt
  T inertia_transverse_rate;  ///< sum dI_p,t/dt
  T flow_a1, flow_a2;           ///< sum mdot a_p^k (propellant stations), k = 1, 2
  T flow_n1, flow_n2;           ///< sum mdot n^k, k = 1, 2
  T roll_damping;               ///< sum mdot r_e^2 / 2
  T thrust;                     ///< sum F
  Vec3<T> force;                ///< sum F d_B
  Vec3<T> moment;               ///< sum (n, offset_y, offset_z) x F d_B
};

template <typename T>
MotorSums<T> SumMotors(const Propulsion<T>& propulsion, const T& t, const T& ambient_pressure_pa) {
  const T zero(0.0);
  MotorSums<T> s{zero, zero, zero, zero, zero, zero, zero, zero, zero, zero, zero, zero, zero,
                 zero, Vec3<T>::Zero(), Vec3<T>::Zero()};
  const T& x_ref = propulsion.dry_station_m;
  for (const Motor<T>& m : propulsion.motors) {
    const MotorState<T> ms = EvaluateMotor(m, t, ambient_pressure_pa);
    const T case_a = m.case_station_m - x_ref;
    const T prop_a = m.propellant_station_m - x_ref;
    const T nozzle_n = m.nozzle_station_m - x_ref;
    const T& mp = ms.propellant_mass_kg;
    const T& mdot = ms.mass_flow_kgps;
    s.mass += m.case_mass_kg + mp;
    s.mass_flow += mdot;
    s.first_moment += m.case_mass_kg * case_a + mp * prop_a;
    s.second_moment += m.case_mass_kg * case_a * case_a + mp * prop_a * prop_a;
    s.inertia_axial += m.case_inertia_axial_kgm2 + ms.propellant_inertia_axial_kgm2;
    s.inertia_transverse += m.case_inertia_transverse_kgm2 + ms.propellant_inertia_transverse_kgm2;
    s.inertia_axial_rate += ms.propellant_inertia_axial_rate;
    s.inertia_transverse_rate += ms.propellant_inertia_transverse_rate;
    s.flow_a1 += mdot * prop_a;
    s.flow_a2 += mdot * prop_a * prop_a;
    s.flow_n1 += mdot * nozzle_n;
    s.flow_n2 += mdot * nozzle_n * nozzle_n;
    s.roll_damping += mdot * (0.5 * m.nozzle_exit_area_m2 / std::numbers::pi);
    const Vec3<T> force = ms.thrust_n * ThrustDirectionB(m);
    s.thrust += ms.thrust_n;
    s.force += force;
    s.moment += Vec3<T>(nozzle_n, m.offset_y_m, m.offset_z_m).cross(force);
  }
  return s;
}

}  // namespace

/// With c = x_cg - x_ref, the header's sums about the CG follow from those about x_ref:
///   sum m_j (a_j - c)^2 = sum m_j a_j^2 - m c^2          (m c = sum m_j a_j, dry a = 0)
///   sum w (a - c)^2     = sum w a^2 - 2 c sum w a + c^2 sum w   (w = mdot)
///   sum (n - c, y, z) x F = sum (n, y, z) x F - c e_x x sum F.
template <typename T>
PropulsionState<T> EvaluatePropulsion(const Propulsion<T>& propulsion, const T& t,
                                      const T& ambient_pressure_pa) {
  const MotorSums<T> sums = SumMotors(propulsion, t, ambient_pressure_pa);
  PropulsionState<T> s;
  s.mass_kg = propulsion.dry_mass_kg + sums.mass;
  s.mass_rate_kgps = -sums.mass_flow;
  const T c = sums.first_moment / s.mass_kg;
  s.cg_station_m = propulsion.dry_station_m + c;
  const T transverse = sums.inertia_transverse + sums.second_moment - s.mass_kg * c * c;
  s.inertia_kgm2 = propulsion.dry_inertia_kgm2 + Vec3<T>(sums.inertia_axial, transverse, transverse);
  // dI_t/dt = sum [dI_p,t/dt + dm_p/dt (x_p - x_cg)^2], dm_p/dt = -mdot.
  const T transfer_rate = sums.flow_a2 - 2.0 * c * sums.flow_a1 + c * c * sums.mass_flow;
  const T transverse_rate = sums.inertia_transverse_rate - transfer_rate;
  s.inertia_rate_kgm2ps = Vec3<T>(sums.inertia_axial_rate, transverse_rate, transverse_rate);
  // Jet damping: roll sum mdot r_e^2 / 2; pitch and yaw sum mdot (x_nozzle - x_cg)^2.
  const T pitch_damping = sums.flow_n2 - 2.0 * c * sums.flow_n1 + c * c * sums.mass_flow;
  s.jet_damping_kgm2ps = Vec3<T>(sums.roll_damping, pitch_damping, pitch_damping);
  s.thrust_force_B = sums.force;
  s.thrust_moment_B = sums.moment - Vec3<T>(c, T(0.0), T(0.0)).cross(sums.force);
  s.thrust_n = sums.thrust;
  return s;
}

template PropulsionState<double> EvaluatePropulsion<double>(const Propulsion<double>&, const double&,
                                                            const double&);
template PropulsionState<Jet> EvaluatePropulsion<Jet>(const Propulsion<Jet>&, const Jet&, const Jet&);

}  // namespace sixdof
