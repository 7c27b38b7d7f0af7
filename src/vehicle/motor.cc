#include "sixdof/vehicle/motor.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

#include "sixdof/core/scalar.h"

namespace sixdof {
namespace {

/// Trapezoid impulse of the curve from its first point to point k (N s, unscaled). Reads the
/// table PrepareMotor filled; sums the segments when it was not filled (never in the
/// right-hand side of a prepared problem).
template <typename T>
double ImpulseAtPoint(const Motor<T>& motor, std::size_t k) {
  const ThrustCurve& c = motor.curve;
  if (motor.impulse_ns.size() == c.time_s.size()) return motor.impulse_ns[k];
  double sum = 0.0;
  for (std::size_t i = 1; i <= k; ++i) {
    sum += 0.5 * (c.thrust_n[i - 1] + c.thrust_n[i]) * (c.time_s[i] - c.time_s[i - 1]);
  }
  return sum;
}

/// The curve at time tau after ignition: thrust (linear between points, zero outside them),
/// impulse since ignition (the exact integral of that interpolant), and whether tau lies
/// within the curve's points.
template <typename T>
struct CurveSample {
  T thrust_n;
  T impulse_ns;
  bool within = false;
};

template <typename T>
CurveSample<T> SampleCurve(const Motor<T>& motor, const T& tau) {
  const std::vector<double>& t = motor.curve.time_s;
  const std::vector<double>& f = motor.curve.thrust_n;
  const double s = Value(tau);
  if (t.size() < 2 || s < t.front()) return {T(0.0), T(0.0), false};
  if (s > t.back()) return {T(0.0), T(ImpulseAtPoint(motor, t.size() - 1)), false};
  // Segment [t_k, t_k+1] holding s; a point itself opens the segment after it (the last
  // point closes the last segment), so tau exactly at a point is on a segment's end.
  const auto first_after = std::upper_bound(t.begin(), t.end(), s);
  const std::size_t k = std::min(static_cast<std::size_t>(first_after - t.begin()), t.size() - 1) - 1;
  const double slope = (f[k + 1] - f[k]) / (t[k + 1] - t[k]);
  const T u = tau - t[k];
  // F = F_k + slope u;  I = I_k + F_k u + slope u^2 / 2.
  return {f[k] + slope * u, ImpulseAtPoint(motor, k) + u * (f[k] + 0.5 * slope * u), true};
}

// ---------------------------------------------------------------------------------------------
// BATES grains

/// Regression depth at which the web or the length is gone: r_i = r_o, or h = 0 (ends burning).
double MaxDepth(const BatesGrains& g) {
  const double web = g.outer_radius_m - g.inner_radius_m;
  return g.radial_only ? web : std::min(web, 0.5 * g.height_m);
}

template <typename T>
T GrainHeight(const BatesGrains& g, const T& x) {
  return g.radial_only ? T(g.height_m) : T(g.height_m) - 2.0 * x;
}

/// Mass of all grains at regression depth x: n rho pi (r_o^2 - (r_i0 + x)^2) h(x).
template <typename T>
T GrainsMassAt(const BatesGrains& g, const T& x) {
  const T ri = g.inner_radius_m + x;
  const double ro2 = g.outer_radius_m * g.outer_radius_m;
  return g.count * g.density_kgpm3 * std::numbers::pi * (ro2 - ri * ri) * GrainHeight(g, x);
}

/// dm/dx = n rho pi [-2 r_i h - 2 (r_o^2 - r_i^2)] (the second term only when the ends burn);
/// negative on [0, x_max) for a grain with r_o > r_i0 and h0 > 0.
template <typename T>
T GrainsMassSlope(const BatesGrains& g, const T& x) {
  const T ri = g.inner_radius_m + x;
  const double ro2 = g.outer_radius_m * g.outer_radius_m;
  T d = -2.0 * ri * GrainHeight(g, x);
  if (!g.radial_only) d -= 2.0 * (ro2 - ri * ri);
  return g.count * g.density_kgpm3 * std::numbers::pi * d;
}

/// The depth x in [0, x_max] with GrainsMassAt(x) = m, for 0 < m < GrainsMassAt(0): Newton
/// from the linear guess, kept inside the bracket [lo, hi] that every evaluation narrows
/// (the mass decreases with x), bisecting when a step would leave it or the slope vanishes.
double SolveDepth(const BatesGrains& g, double m, double m0) {
  const double x_max = MaxDepth(g);
  double lo = 0.0, hi = x_max;
  double x = x_max * (1.0 - m / m0);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double residual = GrainsMassAt(g, x) - m;
    if (residual == 0.0) return x;
    (residual > 0.0 ? lo : hi) = x;
    const double slope = GrainsMassSlope(g, x);
    double next = slope < 0.0 ? x - residual / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    // Converged when the step is at the rounding of x_max (Newton's last step is tiny).
    if (std::abs(next - x) <= 4.0 * 2.2e-16 * x_max || hi - lo <= 4.0 * 2.2e-16 * x_max) return next;
    x = next;
  }
  return x;
}

/// Mean over the grains of d_k^2, d_k = (k - (n-1)/2)(h0 + separation).
double MeanSquaredGrainOffset(const BatesGrains& g) {
  const double pitch = g.height_m + g.separation_m;
  double sum = 0.0;
  for (int k = 0; k < g.count; ++k) {
    const double d = (k - 0.5 * (g.count - 1)) * pitch;
    sum += d * d;
  }
  return g.count > 0 ? sum / g.count : 0.0;
}

/// Fills the propellant inertias and their rates of `state` (its mass and mass flow set)
/// from the grains. A propellant mass m_p0 other than the grains' own m_g scales their
/// density by m_p0 / m_g (so that propellant mass is a smooth parameter): the geometry at
/// mass m_p is that of the grains at m_p m_g / m_p0. Per unit mass, about the centre:
///   g_a(x) = (r_o^2 + r_i^2)/2,   g_t(x) = (r_o^2 + r_i^2)/4 + h^2/12 + mean d_k^2,
/// so I = m_p g(x) and dI/dt = dm_p/dt g + m_p g'(x) dx/dt, dx/dt = (dm_p/dt m_g/m_p0) / (dm/dx),
/// g_a' = r_i, g_t' = r_i/2 - h/3 (h' = -2; r_i/2 when radial_only).
template <typename T>
void SetGrainInertia(const BatesGrains& g, const T& initial_mass_kg, MotorState<T>* state) {
  const double m0 = GrainsMassAt(g, 0.0);
  if (!(Value(state->propellant_mass_kg) > 0.0) || !(m0 > 0.0)) return;  // burnt out: all zero
  const T to_geometric = T(m0) / initial_mass_kg;
  const T m_geometric = state->propellant_mass_kg * to_geometric;
  const double m = Value(m_geometric);
  T x(0.0);
  T dxdt(0.0);
  const T mass_rate = -state->mass_flow_kgps;
  if (m < m0) {
    const double xv = SolveDepth(g, m, m0);
    // One Newton step in T: the same value to rounding, and the derivative of the implicit
    // function x(m_p), dx = dm / (dm/dx). The slope vanishes only at x_max when the web
    // and the half-height are equal (m_p = 0 there, but rounding may leave ~1e-16 kg).
    const double slope_v = GrainsMassSlope(g, xv);
    x = T(xv);
    if (slope_v < 0.0) x += (m_geometric - GrainsMassAt(g, T(xv))) / slope_v;
    const T slope = GrainsMassSlope(g, x);
    if (Value(slope) < 0.0) dxdt = mass_rate * to_geometric / slope;
  }  // else at ignition (rounding): the initial geometry, x = 0
  const double ro2 = g.outer_radius_m * g.outer_radius_m;
  const T ri = g.inner_radius_m + x;
  const T h = GrainHeight(g, x);
  const T ga = 0.5 * (ro2 + ri * ri);
  const T gt = 0.25 * (ro2 + ri * ri) + h * h / 12.0 + MeanSquaredGrainOffset(g);
  const T dga = ri;
  const T dgt = g.radial_only ? T(0.5 * ri) : T(0.5 * ri - h / 3.0);
  const T& mp = state->propellant_mass_kg;
  state->propellant_inertia_axial_kgm2 = mp * ga;
  state->propellant_inertia_transverse_kgm2 = mp * gt;
  state->propellant_inertia_axial_rate = mass_rate * ga + mp * dga * dxdt;
  state->propellant_inertia_transverse_rate = mass_rate * gt + mp * dgt * dxdt;
}

}  // namespace

template <typename T>
void PrepareMotor(Motor<T>* motor) {
  const ThrustCurve& c = motor->curve;
  motor->impulse_ns.assign(c.time_s.size(), 0.0);
  for (std::size_t i = 1; i < c.time_s.size(); ++i) {
    motor->impulse_ns[i] = motor->impulse_ns[i - 1] +
                           0.5 * (c.thrust_n[i - 1] + c.thrust_n[i]) * (c.time_s[i] - c.time_s[i - 1]);
  }
}

template <typename T>
double CurveImpulse(const Motor<T>& motor) {
  return motor.curve.time_s.empty() ? 0.0 : ImpulseAtPoint(motor, motor.curve.time_s.size() - 1);
}

template <typename T>
T ExhaustVelocity(const Motor<T>& motor) {
  if (motor.exhaust_velocity_mps) return *motor.exhaust_velocity_mps;
  return CurveImpulse(motor) / motor.propellant_mass_kg;
}

template <typename T>
T BurnoutTime(const Motor<T>& motor) {
  return motor.ignition_time_s +
         motor.time_scale * (motor.curve.time_s.empty() ? 0.0 : motor.curve.time_s.back());
}

double GrainsPropellantMass(const BatesGrains& grains) { return GrainsMassAt(grains, 0.0); }

template <typename T>
Vec3<T> ThrustDirectionB(const Motor<T>& motor) {
  using std::sqrt;
  using std::tan;
  const Vec3<T> d(T(1.0), tan(motor.misalignment_y_rad), tan(motor.misalignment_z_rad));
  return d / sqrt(d.squaredNorm());  // the norm is >= 1
}

template <typename T>
MotorState<T> EvaluateMotor(const Motor<T>& motor, const T& t, const T& ambient_pressure_pa) {
  const T zero(0.0);
  MotorState<T> state{zero, zero, zero, zero, zero, zero, zero};
  CurveSample<T> curve = SampleCurve(motor, T((t - motor.ignition_time_s) / motor.time_scale));
  curve.thrust_n /= motor.time_scale;  // the impulse is the curve's at tau
  const T scaled = motor.thrust_scale * curve.thrust_n;
  state.thrust_n = scaled;
  if (curve.within && motor.vacuum_thrust && motor.nozzle_exit_area_m2 > 0.0) {
    state.thrust_n = scaled - ambient_pressure_pa * motor.nozzle_exit_area_m2;
    if (Value(state.thrust_n) < 0.0) state.thrust_n = zero;
  }
  if (!(Value(motor.propellant_mass_kg) > 0.0)) return state;  // nothing to burn
  // m_p = m_p0 - I / v_e and mdot = F / v_e from the unscaled curve (vacuum) thrust: the
  // scale is one of specific impulse, so the propellant burns over the same curve. With
  // v_e = I_tot / m_p0 as m_p0 (1 - I / I_tot): exactly 0 at burnout.
  T left, flow;
  if (motor.exhaust_velocity_mps) {
    left = motor.propellant_mass_kg - curve.impulse_ns / *motor.exhaust_velocity_mps;
    flow = curve.thrust_n / *motor.exhaust_velocity_mps;
  } else if (const double total = CurveImpulse(motor); total > 0.0) {
    left = motor.propellant_mass_kg * (1.0 - curve.impulse_ns / total);
    flow = curve.thrust_n * (motor.propellant_mass_kg / total);
  } else {  // a curve without impulse (not a checked one) burns nothing
    left = motor.propellant_mass_kg;
    flow = zero;
  }
  if (Value(left) > 0.0) {
    state.propellant_mass_kg = left;
    state.mass_flow_kgps = flow;
  }
  if (motor.grains) SetGrainInertia(*motor.grains, motor.propellant_mass_kg, &state);
  return state;
}

#define SIXDOF_INSTANTIATE_MOTOR(T)                                                     \
  template void PrepareMotor<T>(Motor<T>*);                                             \
  template double CurveImpulse<T>(const Motor<T>&);                                     \
  template T ExhaustVelocity<T>(const Motor<T>&);                                       \
  template T BurnoutTime<T>(const Motor<T>&);                                           \
  template Vec3<T> ThrustDirectionB<T>(const Motor<T>&);                                \
  template MotorState<T> EvaluateMotor<T>(const Motor<T>&, const T&, const T&)
SIXDOF_INSTANTIATE_MOTOR(double);
SIXDOF_INSTANTIATE_MOTOR(Jet);
#undef SIXDOF_INSTANTIATE_MOTOR

}  // namespace sixdof
