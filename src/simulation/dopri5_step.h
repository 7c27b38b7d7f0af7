#pragma once
// One Dormand-Prince 5(4) step (Dormand & Prince 1980; coefficients and dense output of
// Hairer, Norsett & Wanner, "Solving ODEs I", dopri5). FSAL: the derivative at the new
// point is the seventh stage. The error norm uses value parts only.

#include <cmath>

#include "sixdof/core/scalar.h"
#include "simulation/dense_segment.h"

namespace sixdof {

template <typename T, int N>
struct Dopri5Result {
  Eigen::Matrix<T, N, 1> y_new;
  Eigen::Matrix<T, N, 1> f_new;
  double error_norm = 0.0;  ///< RMS of err_i / (atol + rtol max(|y0_i|, |y1_i|)); <= 1 accepts
  DenseSegment<T, N> dense;
};

/// Weighted RMS norm of a (value-part) vector, scale sc_i = atol + rtol max(|a_i|, |b_i|).
template <typename T, int N>
double WeightedRmsNorm(const Eigen::Matrix<T, N, 1>& v, const Eigen::Matrix<T, N, 1>& a,
                       const Eigen::Matrix<T, N, 1>& b, double rtol, double atol) {
  double sum = 0.0;
  for (int i = 0; i < N; ++i) {
    const double sc = atol + rtol * std::max(std::abs(Value(a(i))), std::abs(Value(b(i))));
    const double r = Value(v(i)) / sc;
    sum += r * r;
  }
  return std::sqrt(sum / N);
}

template <typename T, int N, typename Rhs>
void AttemptDopri5Step(Rhs&& rhs, double t, const Eigen::Matrix<T, N, 1>& y,
                       const Eigen::Matrix<T, N, 1>& f0, double h, double rtol, double atol,
                       Dopri5Result<T, N>* out) {
  using V = Eigen::Matrix<T, N, 1>;
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  constexpr double a21 = 1.0 / 5;
  constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                   a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                   a64 = 49.0 / 176, a65 = -5103.0 / 18656;
  constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192,
                   a75 = -2187.0 / 6784, a76 = 11.0 / 84;
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                   e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
  constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                   d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                   d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
  const T th(h);
  const V& k1 = f0;
  const V k2 = rhs(t + c2 * h, V(y + th * (a21 * k1)));
  const V k3 = rhs(t + c3 * h, V(y + th * (a31 * k1 + a32 * k2)));
  const V k4 = rhs(t + c4 * h, V(y + th * (a41 * k1 + a42 * k2 + a43 * k3)));
  const V k5 = rhs(t + c5 * h, V(y + th * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4)));
  const V k6 = rhs(t + h, V(y + th * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5)));
  out->y_new = y + th * (a71 * k1 + a73 * k3 + a74 * k4 + a75 * k5 + a76 * k6);
  out->f_new = rhs(t + h, out->y_new);
  const V& k7 = out->f_new;
  const V err = th * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
  out->error_norm = WeightedRmsNorm<T, N>(err, y, out->y_new, rtol, atol);

  DenseSegment<T, N>& d = out->dense;
  d.SetEnds(t, h, y, k1, out->y_new, k7);
  d.r5 = th * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);
}

/// Classical fourth-order Runge-Kutta step; f_new is the derivative at the new point.
template <typename T, int N, typename Rhs>
void Rk4Step(Rhs&& rhs, double t, const Eigen::Matrix<T, N, 1>& y,
             const Eigen::Matrix<T, N, 1>& f0, double h, Eigen::Matrix<T, N, 1>* y_new,
             Eigen::Matrix<T, N, 1>* f_new) {
  using V = Eigen::Matrix<T, N, 1>;
  const T th(h);
  const V k2 = rhs(t + 0.5 * h, V(y + T(0.5) * th * f0));
  const V k3 = rhs(t + 0.5 * h, V(y + T(0.5) * th * k2));
  const V k4 = rhs(t + h, V(y + th * k3));
  *y_new = y + th / T(6.0) * (f0 + T(2.0) * k2 + T(2.0) * k3 + k4);
  *f_new = rhs(t + h, *y_new);
}

}  // namespace sixdof
