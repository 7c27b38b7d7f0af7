#pragma once
// The fixed scalar set. Every templated kernel (environment, aerodynamics, dynamics,
// integrators, outputs) is instantiated for exactly these types in its .cc file.
//
//   double  values only
//   Jet     ceres::Jet<double, kJetSize>: value plus kJetSize directional derivatives.
//           kJetSize = 4 is Ceres' default stride of DynamicAutoDiffCostFunction, so the fit
//           evaluates its Jacobian in passes of four parameters and the optimizer's
//           gradient of up to four design variables costs one Jet simulation.

#include <ceres/jet.h>

#include <cmath>

namespace sixdof {

inline constexpr int kJetSize = 4;
using Jet = ceres::Jet<double, kJetSize>;

/// Value part of a scalar: the number a branch, a step-size decision or a table-cell search
/// may look at. Never use it to feed a value back into a derivative-carrying computation.
inline double Value(double x) { return x; }
template <int N>
inline double Value(const ceres::Jet<double, N>& x) { return x.a; }

/// The chain rule applied once: f(x) as a scalar of x's type, given f's value and slope
/// computed in double (cheaper than carrying every intermediate of f as a Jet). For double,
/// f itself; for a Jet, value f and derivatives slope * x.v.
inline double ChainRule(double f, double /*slope*/, double /*x*/) { return f; }
template <int N>
inline ceres::Jet<double, N> ChainRule(double f, double slope, const ceres::Jet<double, N>& x) {
  return ceres::Jet<double, N>(f, slope * x.v);
}

/// Smooth-where-possible Euclidean norm: at exactly zero the derivative is taken as zero
/// instead of the NaN that sqrt'(0) would give (the point is not differentiable).
template <typename T>
T SafeHypot(const T& a, const T& b) {
  using std::sqrt;
  const T s = a * a + b * b;
  if (Value(s) == 0.0) return T(0.0) * a;
  return sqrt(s);
}

/// Same, for three components.
template <typename T>
T SafeNorm3(const T& a, const T& b, const T& c) {
  using std::sqrt;
  const T s = a * a + b * b + c * c;
  if (Value(s) == 0.0) return T(0.0) * a;
  return sqrt(s);
}

}  // namespace sixdof

/// Explicitly instantiate a class or function template for every scalar of the fixed set.
/// Usage in a .cc file: SIXDOF_INSTANTIATE_CLASS(Us1976Atmosphere) for class templates, or a
/// hand-written `template Foo<double>(...); template Foo<Jet>(...);` pair for functions.
#define SIXDOF_INSTANTIATE_CLASS(name) \
  template class name<double>;        \
  template class name<::sixdof::Jet>
#define SIXDOF_INSTANTIATE_STRUCT(name) \
  template struct name<double>;        \
  template struct name<::sixdof::Jet>
