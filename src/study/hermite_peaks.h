#pragma once
// Local maxima of a sampled signal (metrics.h): the C1 cubic Hermite spline through the
// samples with three-point slopes, its derivative's roots located per interval (a quadratic),
// the spline evaluated there in T. Private to src/optimization.

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sixdof/core/scalar.h"

namespace sixdof {

template <typename T>
struct LocalPeak {
  T value;        ///< spline value at the peak, with derivatives at the fixed peak time
  double time_s;  ///< where (double)
};

/// Slope of the spline at sample k: the derivative of the parabola through k-1, k, k+1
/// (one-sided parabola at the ends; the chord with two samples).
template <typename T>
T SplineSlope(const std::vector<T>& t, const std::vector<T>& y, std::size_t k) {
  const std::size_t n = t.size();
  if (n < 2) return T(0.0);
  if (n == 2) return (y[1] - y[0]) / (t[1] - t[0]);
  std::size_t i = k == 0 ? 1 : (k == n - 1 ? n - 2 : k);  // centre of the three points
  const T h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
  const T d0 = (y[i] - y[i - 1]) / h0, d1 = (y[i + 1] - y[i]) / h1;
  if (k == i) return (h1 * d0 + h0 * d1) / (h0 + h1);
  // Parabola derivative at the end point: d0 - h0 (d1 - d0)/(h0 + h1) at the left end,
  // d1 + h1 (d1 - d0)/(h0 + h1) at the right end.
  const T curvature = (d1 - d0) / (h0 + h1);
  return k == 0 ? d0 - h0 * curvature : d1 + h1 * curvature;
}

/// Spline value on [t_k, t_k+1] at fraction s (double) of the interval.
template <typename T>
T SplineValue(const T& y0, const T& y1, const T& m0, const T& m1, const T& h, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return T(2.0 * s3 - 3.0 * s2 + 1.0) * y0 + T(s3 - 2.0 * s2 + s) * h * m0 +
         T(-2.0 * s3 + 3.0 * s2) * y1 + T(s3 - s2) * h * m1;
}

/// Local maxima of the spline restricted to each run [a, b] of samples: interior roots of the
/// derivative with negative curvature, and a run's end points where the spline decreases
/// into the run. Never empty for a non-empty run list (a one-sample run is its own peak).
template <typename T>
std::vector<LocalPeak<T>> FindLocalPeaks(const std::vector<T>& t, const std::vector<T>& y,
                                         const std::vector<std::pair<std::size_t, std::size_t>>& runs) {
  std::vector<LocalPeak<T>> peaks;
  for (const auto& [a, b] : runs) {
    if (a == b) {
      peaks.push_back({y[a], Value(t[a])});
      continue;
    }
    std::vector<T> m(b - a + 1);
    for (std::size_t k = a; k <= b; ++k) m[k - a] = SplineSlope(t, y, k);
    if (Value(m.front()) <= 0.0) peaks.push_back({y[a], Value(t[a])});
    for (std::size_t k = a; k < b; ++k) {
      const double h = Value(t[k + 1]) - Value(t[k]);
      const double y0 = Value(y[k]), y1 = Value(y[k + 1]);
      const double hm0 = h * Value(m[k - a]), hm1 = h * Value(m[k + 1 - a]);
      // d/ds of the spline: A s^2 + B s + C.
      const double A = 6.0 * (y0 - y1) + 3.0 * (hm0 + hm1);
      const double B = 6.0 * (y1 - y0) - 4.0 * hm0 - 2.0 * hm1;
      const double C = hm0;
      double roots[2];
      int count = 0;
      const double scale = std::abs(A) + std::abs(B) + std::abs(C);
      if (std::abs(A) <= 1e-14 * scale) {
        if (B != 0.0) roots[count++] = -C / B;
      } else {
        const double disc = B * B - 4.0 * A * C;
        if (disc >= 0.0) {
          const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
          roots[count++] = q / A;
          if (q != 0.0) roots[count++] = C / q;
        }
      }
      for (int r = 0; r < count; ++r) {
        const double s = roots[r];
        if (!(s >= 0.0 && s < 1.0) || 2.0 * A * s + B >= 0.0) continue;
        const T hT = t[k + 1] - t[k];
        peaks.push_back({SplineValue(y[k], y[k + 1], m[k - a], m[k + 1 - a], hT, s),
                         Value(t[k]) + s * h});
      }
    }
    if (Value(m.back()) >= 0.0) peaks.push_back({y[b], Value(t[b])});
  }
  return peaks;
}

/// The spline at `per_interval` evenly spaced points of every interval of each run (the
/// run's first sample included, its last too): fixed fractions s, so each value is a smooth
/// function of the samples.
template <typename T>
std::vector<T> SplineSubsamples(const std::vector<T>& t, const std::vector<T>& y,
                                const std::vector<std::pair<std::size_t, std::size_t>>& runs,
                                int per_interval) {
  std::vector<T> out;
  for (const auto& [a, b] : runs) {
    T m0 = SplineSlope(t, y, a);
    for (std::size_t k = a; k < b; ++k) {
      const T m1 = SplineSlope(t, y, k + 1);
      const T h = t[k + 1] - t[k];
      for (int j = 0; j < per_interval; ++j) {
        out.push_back(SplineValue(y[k], y[k + 1], m0, m1, h, static_cast<double>(j) / per_interval));
      }
      m0 = m1;
    }
    out.push_back(y[b]);
  }
  return out;
}

/// A terminal event can end the flight a hair after the last regular sample; that interval
/// would make the spline's slopes ill-conditioned. Drops the sample before the final one
/// when the final interval is shorter than 1e-3 of the one before it.
template <typename T>
void DropCrowdedSample(std::vector<T>* time, std::map<std::string, std::vector<T>, std::less<>>* values) {
  const std::size_t n = time->size();
  if (n < 3) return;
  const double last = Value((*time)[n - 1]) - Value((*time)[n - 2]);
  const double before = Value((*time)[n - 2]) - Value((*time)[n - 3]);
  if (last >= 1e-3 * before) return;
  time->erase(time->begin() + static_cast<long>(n - 2));
  for (auto& [name, v] : *values) v.erase(v.begin() + static_cast<long>(n - 2));
}

}  // namespace sixdof
