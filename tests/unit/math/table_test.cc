// Table: FROMRA multilinear interpolation/extrapolation and the C1 monotone cubic mode, in 1-4
// variables, double and Jet; validation messages.

#include "sixdof/math/table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "sixdof/core/error.h"
#include "sixdof/core/scalar.h"
#include "sixdof/math/linear_table_1d.h"
#include "support/input_messages.h"

namespace sixdof {
namespace {

using testing::Contains;

constexpr double kExact = 1e-12;  // round-off level for O(1) data

/// Values of f on the grid, last axis fastest.
std::vector<double> Tabulate(const std::vector<std::vector<double>>& axes,
                             const std::function<double(const std::vector<double>&)>& f) {
  std::size_t total = 1;
  for (const auto& a : axes) total *= a.size();
  std::vector<double> values(total);
  std::vector<double> x(axes.size());
  for (std::size_t k = 0; k < total; ++k) {
    std::size_t rest = k;
    for (std::size_t i = axes.size(); i-- > 0;) {
      x[i] = axes[i][rest % axes[i].size()];
      rest /= axes[i].size();
    }
    values[k] = f(x);
  }
  return values;
}

double Eval(const Table& t, const std::vector<double>& x) {
  return t.Evaluate<double>(std::span<const double>(x));
}

/// Value and gradient through Jet (the first x.size() <= 4 directions seeded).
std::vector<double> JetGradient(const Table& t, const std::vector<double>& x, double* value) {
  std::vector<Jet> xj(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) xj[i] = Jet(x[i], static_cast<int>(i));
  const Jet r = t.Evaluate<Jet>(std::span<const Jet>(xj));
  if (value != nullptr) *value = r.a;
  std::vector<double> g(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) g[i] = r.v[static_cast<int>(i)];
  return g;
}

/// A multilinear function of up to 4 variables with all interaction terms.
double Multilinear(const std::vector<double>& x) {
  static const double c[16] = {0.7, -1.3, 2.1, 0.4, -0.6, 1.7, -0.9, 0.25,
                               0.3, -0.45, 0.8, -1.1, 0.55, 0.15, -0.35, 0.95};
  double sum = 0.0;
  for (int s = 0; s < (1 << x.size()); ++s) {
    double term = c[s];
    for (std::size_t i = 0; i < x.size(); ++i) {
      if ((s >> i) & 1) term *= x[i];
    }
    sum += term;
  }
  return sum;
}

// Non-uniform axes used throughout.
const std::vector<std::vector<double>> kAxes = {
    {0.0, 0.5, 0.8, 1.2, 2.0, 3.5},  // e.g. Mach
    {-10.0, -2.0, 0.0, 4.0, 15.0},   // angle of attack
    {0.0, 45.0, 90.0, 180.0},        // roll
    {1.0, 2.0, 4.0},
};

std::vector<std::vector<double>> FirstAxes(int n) {
  return std::vector<std::vector<double>>(kAxes.begin(), kAxes.begin() + n);
}

/// Random points over the grid range widened by half its span on each side (outside too),
/// kept at least `margin` (relative to the span) away from every breakpoint.
std::vector<std::vector<double>> RandomPoints(const std::vector<std::vector<double>>& axes,
                                              int count, double margin, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::vector<double>> points;
  while (static_cast<int>(points.size()) < count) {
    std::vector<double> x(axes.size());
    bool ok = true;
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const double lo = axes[i].front();
      const double span = axes[i].back() - lo;
      std::uniform_real_distribution<double> u(lo - 0.5 * span, lo + 1.5 * span);
      x[i] = u(rng);
      for (double b : axes[i]) ok = ok && std::abs(x[i] - b) > margin * span;
    }
    if (ok) points.push_back(x);
  }
  return points;
}

// ----------------------------------------------------------------------------------------------
// kLinear (FROMRA), hand-computed values

TEST(TableLinearTest, OneVariableInsideOutsideAndAtNodes) {
  // x = 0, 1, 3; f = 1, 3, 2. Slopes: 2 on [0,1], -0.5 on [1,3].
  const Table t("cx", {{0.0, 1.0, 3.0}}, {1.0, 3.0, 2.0});
  EXPECT_EQ(t.dimension(), 1);
  EXPECT_DOUBLE_EQ(t.Evaluate(0.5), 2.0);    // 1 + 0.5 * 2
  EXPECT_DOUBLE_EQ(t.Evaluate(2.0), 2.5);    // 3 + 1 * (-0.5)
  EXPECT_DOUBLE_EQ(t.Evaluate(-1.0), -1.0);  // first cell continued: 1 - 1 * 2
  EXPECT_DOUBLE_EQ(t.Evaluate(5.0), 1.0);    // last cell continued: 2 + 2 * (-0.5)
  EXPECT_DOUBLE_EQ(t.Evaluate(0.0), 1.0);
  EXPECT_DOUBLE_EQ(t.Evaluate(1.0), 3.0);
  EXPECT_DOUBLE_EQ(t.Evaluate(3.0), 2.0);
}

TEST(TableLinearTest, TwoVariablesBilinear) {
  // x = 0, 2; y = 0, 1, 4; f(0, y) = 1, 2, 5; f(2, y) = 3, 6, 7 (last axis fastest).
  const Table t("cy", {{0.0, 2.0}, {0.0, 1.0, 4.0}}, {1.0, 2.0, 5.0, 3.0, 6.0, 7.0});
  // (0.5, 2): t_y = 1/3 in [1, 4]: f(0, 2) = 2 + 3/3 = 3; f(2, 2) = 6 + 1/3 = 19/3;
  // t_x = 0.25: 3 + 0.25 * (19/3 - 3) = 3 + 5/6 = 23/6.
  EXPECT_NEAR(t.Evaluate(0.5, 2.0), 23.0 / 6.0, kExact);
  // (3, 5), outside in both: t_y = 4/3: f(0, 5) = 2 + 4 = 6; f(2, 5) = 6 + 4/3 = 22/3;
  // t_x = 1.5: 6 + 1.5 * 4/3 = 8.
  EXPECT_NEAR(t.Evaluate(3.0, 5.0), 8.0, kExact);
  // (-1, -1): t_y = -1 in [0, 1]: f(0, -1) = 1 - 1 = 0; f(2, -1) = 3 - 3 = 0 -> 0.
  EXPECT_NEAR(t.Evaluate(-1.0, -1.0), 0.0, kExact);
  EXPECT_DOUBLE_EQ(t.Evaluate(2.0, 1.0), 6.0);  // a node
}

TEST(TableLinearTest, ThreeVariablesTrilinear) {
  // Unit cube, z = 0, 2. Corners f(i, j, k): 000=0 001=1 010=2 011=5 100=3 101=4 110=7 111=11.
  const Table t("cz", {{0.0, 1.0}, {0.0, 1.0}, {0.0, 2.0}}, {0, 1, 2, 5, 3, 4, 7, 11});
  // (0.25, 0.5, 0.5): t = (0.25, 0.5, 0.25).
  // along z: (0,0) 0 + 0.25 = 0.25; (0,1) 2 + 0.75 = 2.75; (1,0) 3.25; (1,1) 7 + 1 = 8;
  // along y: x=0: 1.5; x=1: 5.625;  along x: 1.5 + 0.25 * 4.125 = 2.53125.
  EXPECT_NEAR(t.Evaluate(0.25, 0.5, 0.5), 2.53125, kExact);
  // Centre: the mean of the corners, 33/8.
  EXPECT_NEAR(t.Evaluate(0.5, 0.5, 1.0), 33.0 / 8.0, kExact);
  EXPECT_DOUBLE_EQ(t.Evaluate(1.0, 0.0, 2.0), 4.0);  // node (1, 0, 1): value index 5
  // Outside: (2, 0, 0): t_x = 2 on the x edge from 0 to 3 -> 6.
  EXPECT_NEAR(t.Evaluate(2.0, 0.0, 0.0), 6.0, kExact);
}

TEST(TableLinearTest, ReproducesMultilinearFunctionsInsideAndOutside) {
  for (int n = 1; n <= 4; ++n) {
    const auto axes = FirstAxes(n);
    const Table t("f", axes, Tabulate(axes, Multilinear));
    for (const auto& x : RandomPoints(axes, 300, 0.0, 10u + n)) {
      const double expected = Multilinear(x);
      EXPECT_NEAR(Eval(t, x), expected, 1e-10 * std::max(1.0, std::abs(expected)))
          << "dimension " << n;
    }
  }
}

TEST(TableLinearTest, AgreesWithLinearTable1DOnShortAndLongAxes) {
  // Axes of up to 16 breakpoints and longer ones are searched differently; both must pick the
  // same cells as the 1-D FROMRA table, also exactly at breakpoints and outside.
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> step(0.05, 1.0), value(-5.0, 5.0);
  for (int n : {2, 3, 15, 16, 17, 40, 200}) {
    std::vector<double> x(static_cast<std::size_t>(n)), y(static_cast<std::size_t>(n));
    double at = -3.0;
    for (int k = 0; k < n; ++k) {
      x[k] = at;
      at += step(rng);
      y[k] = value(rng);
    }
    const Table t("f", {x}, y);
    const LinearTable1D reference(x, y);
    std::vector<double> queries = x;
    std::uniform_real_distribution<double> q(x.front() - 2.0, x.back() + 2.0);
    for (int k = 0; k < 500; ++k) queries.push_back(q(rng));
    for (double xq : queries) {
      EXPECT_NEAR(t.Evaluate(xq), reference.Evaluate(xq), 1e-12) << n << " breakpoints, x " << xq;
      EXPECT_NEAR(t.Evaluate(Jet(xq, 0)).v[0], reference.Evaluate(Jet(xq, 0)).v[0], 1e-9)
          << n << " breakpoints, x " << xq;
    }
    // A long axis inside a 2-D table.
    const std::vector<std::vector<double>> axes2 = {{0.0, 1.0}, x};
    const Table t2("f", axes2, Tabulate(axes2, [](const std::vector<double>& p) {
                     return p[0] * 2.0 + 0.5 * p[1] - p[0] * p[1];
                   }));
    for (double xq : queries) {
      EXPECT_NEAR(t2.Evaluate(0.25, xq), 0.5 + 0.5 * xq - 0.25 * xq, 1e-11);
    }
  }
}

TEST(TableLinearTest, NanArgumentGivesNan) {
  const Table t("f", {{0.0, 1.0, 2.0}}, {0.0, 1.0, 0.0});
  EXPECT_TRUE(std::isnan(t.Evaluate(std::nan(""))));
}

// ----------------------------------------------------------------------------------------------
// kMonotoneCubic

TEST(TableCubicTest, HandComputedPchip) {
  // x = 0, 1, 2; f = 0, 1, 4. Secants 1, 3.
  // Interior slope (weighted harmonic mean, h = 1): w1 = w2 = 3: 6 / (3/1 + 3/3) = 1.5.
  // End slopes: d0 = ((2+1) * 1 - 1 * 3) / 2 = 0; d2 = (3 * 3 - 1 * 1) / 2 = 4.
  // Hermite at t = 0.5: h00 = h01 = 0.5, h10 = 0.125, h11 = -0.125 (times h = 1).
  const Table t("f", {{0.0, 1.0, 2.0}}, {0.0, 1.0, 4.0}, Interpolation::kMonotoneCubic);
  EXPECT_NEAR(t.Evaluate(0.5), 0.5 - 1.5 * 0.125, kExact);                     // 0.3125
  EXPECT_NEAR(t.Evaluate(1.5), 0.5 + 1.5 * 0.125 + 4.0 * 0.5 - 0.5, kExact);  // 2.1875
  EXPECT_NEAR(t.Evaluate(3.0), 4.0 + 4.0 * 1.0, kExact);  // end slope 4 continued
  EXPECT_NEAR(t.Evaluate(-1.0), 0.0, kExact);             // end slope 0 continued
  // Derivative at the interior node is the PCHIP slope.
  const Jet d = t.Evaluate(Jet(1.0, 0));
  EXPECT_NEAR(d.v[0], 1.5, kExact);
}

TEST(TableCubicTest, ReproducesDataAtNodes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int n = 1; n <= 3; ++n) {
    const auto axes = FirstAxes(n);
    const auto values = Tabulate(axes, [&](const std::vector<double>&) { return u(rng); });
    const Table t("f", axes, values, Interpolation::kMonotoneCubic);
    const auto grid = Tabulate(axes, [](const std::vector<double>&) { return 0.0; });
    std::size_t k = 0;
    Tabulate(axes, [&](const std::vector<double>& x) {
      EXPECT_NEAR(Eval(t, x), values[k], kExact) << "dimension " << n << " node " << k;
      ++k;
      return 0.0;
    });
    EXPECT_EQ(k, grid.size());
  }
}

TEST(TableCubicTest, ReproducesMultilinearFunctionsInsideAndOutside) {
  for (int n = 1; n <= 4; ++n) {
    const auto axes = FirstAxes(n);
    const Table t("f", axes, Tabulate(axes, Multilinear), Interpolation::kMonotoneCubic);
    for (const auto& x : RandomPoints(axes, 300, 0.0, 20u + n)) {
      const double expected = Multilinear(x);
      EXPECT_NEAR(Eval(t, x), expected, 1e-10 * std::max(1.0, std::abs(expected)))
          << "dimension " << n;
    }
  }
}

TEST(TableCubicTest, C1AcrossNodesInOneVariable) {
  const std::vector<double> x = {0.0, 0.3, 1.0, 1.4, 2.5, 4.0};
  const std::vector<double> y = {1.0, 1.8, 2.0, 0.5, 0.7, 3.0};
  const Table cubic("f", {x}, y, Interpolation::kMonotoneCubic);
  const Table linear("f", {x}, y);
  const double h = 1e-6;
  for (double xk : x) {  // interior nodes and both ends (linear extrapolation beyond)
    const double right = (cubic.Evaluate(xk + h) - cubic.Evaluate(xk)) / h;
    const double left = (cubic.Evaluate(xk) - cubic.Evaluate(xk - h)) / h;
    EXPECT_NEAR(left, right, 1e-4) << "node " << xk;
  }
  // The check has teeth: FROMRA's slope jumps at an interior node.
  const double right = (linear.Evaluate(1.0 + h) - linear.Evaluate(1.0)) / h;
  const double left = (linear.Evaluate(1.0) - linear.Evaluate(1.0 - h)) / h;
  EXPECT_GT(std::abs(left - right), 1.0);
}

TEST(TableCubicTest, C1AcrossCellFacesInTwoAndThreeVariables) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 2; n <= 3; ++n) {
    const auto axes = FirstAxes(n);
    const auto values = Tabulate(axes, [&](const std::vector<double>&) { return u(rng); });
    const Table t("f", axes, values, Interpolation::kMonotoneCubic);
    // For each axis, cross each breakpoint at random positions of the other variables; every
    // partial derivative must be continuous there.
    for (const auto& p : RandomPoints(axes, 20, 0.01, 30u + n)) {
      for (int face = 0; face < n; ++face) {
        for (double b : axes[face]) {
          std::vector<double> lo = p, hi = p;
          lo[face] = b - 1e-9;
          hi[face] = b + 1e-9;
          const auto g_lo = JetGradient(t, lo, nullptr);
          const auto g_hi = JetGradient(t, hi, nullptr);
          for (int i = 0; i < n; ++i) {
            EXPECT_NEAR(g_lo[i], g_hi[i], 1e-6 * std::max(1.0, std::abs(g_hi[i])))
                << "dimension " << n << " face axis " << face << " at " << b << ", d/dx" << i;
          }
        }
      }
    }
  }
}

TEST(TableCubicTest, MonotoneWithoutOvershootOnMonotoneData) {
  // Steep and flat pieces and a step: a plain cubic spline would overshoot here.
  const std::vector<double> x = {0.0, 1.0, 1.5, 2.0, 5.0, 6.0, 6.1, 9.0};
  const std::vector<double> y = {0.0, 0.0, 0.1, 3.0, 3.05, 10.0, 10.0, 10.5};
  const Table t("f", {x}, y, Interpolation::kMonotoneCubic);
  double previous = t.Evaluate(-1.0);
  for (double xi = -1.0; xi <= 10.0; xi += 1e-3) {
    const double v = t.Evaluate(xi);
    EXPECT_GE(v, previous - 1e-14) << "at " << xi;
    previous = v;
    // No overshoot: inside a cell the value stays between the cell's data.
    const auto cell = std::upper_bound(x.begin(), x.end(), xi);
    if (cell != x.begin() && cell != x.end()) {
      const std::size_t j = static_cast<std::size_t>(cell - x.begin()) - 1;
      EXPECT_GE(v, std::min(y[j], y[j + 1]) - 1e-14);
      EXPECT_LE(v, std::max(y[j], y[j + 1]) + 1e-14);
    }
  }
  // Flat data stays flat (zero slopes at the flat pieces' nodes).
  EXPECT_DOUBLE_EQ(t.Evaluate(0.5), 0.0);
  EXPECT_DOUBLE_EQ(t.Evaluate(6.05), 10.0);
  // Decreasing data: monotone decreasing.
  std::vector<double> yd(y.rbegin(), y.rend());
  const Table d("f", {x}, yd, Interpolation::kMonotoneCubic);
  previous = d.Evaluate(-1.0);
  for (double xi = -1.0; xi <= 10.0; xi += 1e-3) {
    const double v = d.Evaluate(xi);
    EXPECT_LE(v, previous + 1e-14) << "at " << xi;
    previous = v;
  }
}

TEST(TableCubicTest, MonotoneAlongGridLinesOfATwoVariableTable) {
  // Data increasing in x; along every grid line y = y_j the interpolant is the 1-D PCHIP.
  const std::vector<double> x = {0.0, 1.0, 1.5, 2.0, 5.0};
  const std::vector<double> y = {0.0, 1.0, 3.0};
  const std::vector<double> values = {0.0, 0.0, 1.0, 0.1, 0.0, 2.0, 3.0, 0.5, 2.5,
                                      3.05, 0.6, 2.6, 10.0, 0.7, 9.0};
  const Table t("f", {x, y}, values, Interpolation::kMonotoneCubic);
  for (std::size_t j = 0; j < y.size(); ++j) {
    std::vector<double> line;
    for (std::size_t i = 0; i < x.size(); ++i) line.push_back(values[i * y.size() + j]);
    const Table one("f", {x}, line, Interpolation::kMonotoneCubic);
    double previous = -1e300;
    for (double xi = -1.0; xi <= 6.0; xi += 1e-3) {
      const double v = t.Evaluate(xi, y[j]);
      EXPECT_NEAR(v, one.Evaluate(xi), 1e-12);
      EXPECT_GE(v, previous - 1e-14);
      previous = v;
    }
  }
}

TEST(TableCubicTest, SeparableDataGiveTheProductOfOneDimensionalInterpolants) {
  const std::vector<double> x = {0.0, 0.5, 2.0, 3.0};
  const std::vector<double> y = {-1.0, 0.0, 0.5, 2.0, 2.5};
  const std::vector<double> a = {1.0, 2.0, 2.2, 5.0};
  const std::vector<double> b = {-1.0, 0.5, 0.4, 3.0, 0.0};
  std::vector<double> ab;
  for (double ai : a) {
    for (double bj : b) ab.push_back(ai * bj);
  }
  const Table t("f", {x, y}, ab, Interpolation::kMonotoneCubic);
  const Table ta("a", {x}, a, Interpolation::kMonotoneCubic);
  const Table tb("b", {y}, b, Interpolation::kMonotoneCubic);
  for (const auto& p : RandomPoints({x, y}, 200, 0.0, 5u)) {
    EXPECT_NEAR(t.Evaluate(p[0], p[1]), ta.Evaluate(p[0]) * tb.Evaluate(p[1]), 1e-12);
  }
}

TEST(TableCubicTest, LinearBeyondTheEnds) {
  const Table t("f", {{0.0, 1.0, 2.0, 4.0}}, {0.0, 2.0, 3.0, 3.5}, Interpolation::kMonotoneCubic);
  // Second differences vanish outside, and the slope there is the end node's.
  for (double x0 : {-3.0, 5.0}) {
    const double d2 = t.Evaluate(x0 - 0.5) - 2.0 * t.Evaluate(x0) + t.Evaluate(x0 + 0.5);
    EXPECT_NEAR(d2, 0.0, 1e-12);
  }
  EXPECT_NEAR(t.Evaluate(Jet(-2.0, 0)).v[0], t.Evaluate(Jet(0.0, 0)).v[0], 1e-12);
  EXPECT_NEAR(t.Evaluate(Jet(7.0, 0)).v[0], t.Evaluate(Jet(4.0, 0)).v[0], 1e-12);
}

// ----------------------------------------------------------------------------------------------
// Automatic differentiation through every lookup

class TableAdTest : public ::testing::TestWithParam<std::tuple<Interpolation, int>> {};

TEST_P(TableAdTest, JetDerivativesMatchCentralDifferences) {
  const auto [mode, n] = GetParam();
  const auto axes = FirstAxes(n);
  std::mt19937 rng(100u + n);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const auto values = Tabulate(axes, [&](const std::vector<double>&) { return u(rng); });
  const Table t("f", axes, values, mode);
  // Away from breakpoints (FROMRA has kinks there), inside and outside the grid.
  for (const auto& x : RandomPoints(axes, 100, 1e-3, 200u + n)) {
    double value = 0.0;
    const auto g = JetGradient(t, x, &value);
    EXPECT_DOUBLE_EQ(value, Eval(t, x));
    for (int i = 0; i < n; ++i) {
      const double h = 1e-6 * (axes[i].back() - axes[i].front());
      std::vector<double> xp = x, xm = x;
      xp[i] += h;
      xm[i] -= h;
      const double fd = (Eval(t, xp) - Eval(t, xm)) / (2.0 * h);
      EXPECT_NEAR(g[i], fd, 1e-6 * std::max(1.0, std::abs(fd)))
          << "dimension " << n << " axis " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllModesAndDimensions, TableAdTest,
    ::testing::Combine(::testing::Values(Interpolation::kLinear, Interpolation::kMonotoneCubic),
                       ::testing::Values(1, 2, 3, 4)));

TEST(TableAdTest, ConvenienceOverloadsAgreeWithTheSpan) {
  const auto axes = FirstAxes(3);
  const Table t("f", axes, Tabulate(axes, [](const std::vector<double>& x) {
                  return std::sin(x[0]) + x[1] * x[2] * 1e-3;
                }));
  const std::array<double, 3> x = {0.9, 3.0, 100.0};
  EXPECT_EQ(t.Evaluate(x[0], x[1], x[2]), t.Evaluate<double>(std::span<const double>(x)));
  const Jet j = t.Evaluate(Jet(0.9, 0), Jet(3.0, 1), Jet(100.0, 2));
  EXPECT_EQ(j.a, t.Evaluate(x[0], x[1], x[2]));
}

// ----------------------------------------------------------------------------------------------
// Validation

InputIssue ConstructionIssue(std::vector<std::vector<double>> axes, std::vector<double> values) {
  try {
    Table("cy", std::move(axes), std::move(values));
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].key_path, "cy");
    return e.issues()[0];
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

TEST(TableValidationTest, BreakpointsNotIncreasingNameAxisAndIndex) {
  const InputIssue issue = ConstructionIssue({{0, 1}, {0, 1, 1, 2}}, std::vector<double>(8, 0.0));
  EXPECT_TRUE(Contains(issue.expected, "axis 1, breakpoint 2"));
  EXPECT_TRUE(Contains(issue.expected, "strictly increasing"));
  EXPECT_EQ(issue.value, "1");
  const InputIssue decreasing = ConstructionIssue({{0, 2, 1}}, {0, 0, 0});
  EXPECT_TRUE(Contains(decreasing.expected, "axis 0, breakpoint 2"));
}

TEST(TableValidationTest, TooFewBreakpoints) {
  const InputIssue issue = ConstructionIssue({{0, 1}, {5}}, {0, 0});
  EXPECT_TRUE(Contains(issue.expected, "axis 1: at least 2 breakpoints"));
}

TEST(TableValidationTest, NonFiniteBreakpointAndValue) {
  const InputIssue b = ConstructionIssue({{0, 1, NAN}}, {0, 0, 0});
  EXPECT_TRUE(Contains(b.expected, "axis 0, breakpoint 2: a finite number"));
  const InputIssue v = ConstructionIssue({{0, 1}, {0, 1, 2}}, {0, 0, 0, 0, INFINITY, 0});
  EXPECT_TRUE(Contains(v.expected, "value 4 (breakpoint indices 1, 1"));
}

TEST(TableValidationTest, WrongValueCountAndDimension) {
  const InputIssue count = ConstructionIssue({{0, 1}, {0, 1, 2}}, {0, 0, 0, 0, 0});
  EXPECT_TRUE(Contains(count.expected, "2 x 3 = 6 values"));
  EXPECT_EQ(count.value, "5 values");
  const InputIssue none = ConstructionIssue({}, {});
  EXPECT_TRUE(Contains(none.expected, "1 to 4"));
  const InputIssue five = ConstructionIssue({{0, 1}, {0, 1}, {0, 1}, {0, 1}, {0, 1}},
                                            std::vector<double>(32, 0.0));
  EXPECT_TRUE(Contains(five.expected, "1 to 4"));
}

TEST(TableValidationTest, MessageNamesTheTable) {
  try {
    Table("cm_alpha", {{0, 1, 0.5}}, {0, 0, 0});
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), "cm_alpha"));
    EXPECT_TRUE(Contains(e.what(), "axis 0, breakpoint 2"));
  }
}

TEST(TableTest, Accessors) {
  const Table t("cx", {{0, 1}, {2, 3, 4}}, {1, 2, 3, 4, 5, 6}, Interpolation::kMonotoneCubic);
  EXPECT_EQ(t.name(), "cx");
  EXPECT_EQ(t.dimension(), 2);
  EXPECT_EQ(t.axes()[1], (std::vector<double>{2, 3, 4}));
  EXPECT_EQ(t.values().size(), 6u);
  EXPECT_EQ(t.mode(), Interpolation::kMonotoneCubic);
  EXPECT_FALSE(t.empty());
  EXPECT_TRUE(Table().empty());
  const Table copy = t;  // copies evaluate like the original
  EXPECT_EQ(copy.Evaluate(0.3, 2.5), t.Evaluate(0.3, 2.5));
}

}  // namespace
}  // namespace sixdof
