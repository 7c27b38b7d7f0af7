#include "sixdof/math/table.h"

#include <cmath>
#include <cstdlib>
#include <utility>

#include "sixdof/core/error.h"
#include "sixdof/core/format_number.h"
#include "math/table_grid.h"

namespace sixdof {
namespace {

[[noreturn]] void Fail(const std::string& name, std::string value, std::string expected) {
  throw InputError(InputIssue{"", name, 0, std::move(value), std::move(expected)});
}

int Sign(double v) { return (v > 0.0) - (v < 0.0); }

/// Fritsch-Carlson / PCHIP nodal slopes of y (n values, stride ys) on breakpoints b, written to
/// d (stride ds). Interior: Fritsch-Butland weighted harmonic mean of the adjacent secants, 0 at
/// a local extremum or flat piece; ends: the shape-preserving one-sided three-point formula;
/// n == 2: the secant.
void PchipSlopes(const double* b, int n, const double* y, std::size_t ys, double* d,
                 std::size_t ds) {
  auto h = [&](int k) { return b[k + 1] - b[k]; };
  auto s = [&](int k) { return (y[(k + 1) * ys] - y[k * ys]) / h(k); };
  if (n == 2) {
    d[0] = d[ds] = s(0);
    return;
  }
  for (int k = 1; k < n - 1; ++k) {
    const double s0 = s(k - 1);
    const double s1 = s(k);
    double v = 0.0;
    if (s0 * s1 > 0.0) {
      const double w1 = 2.0 * h(k) + h(k - 1);
      const double w2 = h(k) + 2.0 * h(k - 1);
      v = (w1 + w2) / (w1 / s0 + w2 / s1);
    }
    d[k * ds] = v;
  }
  auto end = [](double h0, double h1, double s0, double s1) {
    double v = ((2.0 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
    if (Sign(v) != Sign(s0)) {
      v = 0.0;
    } else if (Sign(s0) != Sign(s1) && std::abs(v) > std::abs(3.0 * s0)) {
      v = 3.0 * s0;
    }
    return v;
  };
  d[0] = end(h(0), h(1), s(0), s(1));
  d[(n - 1) * ds] = end(h(n - 2), h(n - 3), s(n - 2), s(n - 3));
}

}  // namespace

Table::Table(std::string name, std::vector<std::vector<double>> axes, std::vector<double> values,
             Interpolation mode)
    : name_(std::move(name)), axes_(std::move(axes)), values_(std::move(values)), mode_(mode) {
  Validate();
  dimension_ = static_cast<int>(axes_.size());
  grid_ = InternTableGrid(axes_, mode_);
  if (mode_ == Interpolation::kMonotoneCubic) BuildHermite();
}

void Table::Validate() const {
  const int n_axes = static_cast<int>(axes_.size());
  if (n_axes < 1 || n_axes > kMaxTableDimension) {
    Fail(name_, std::to_string(n_axes) + " axes",
         "1 to " + std::to_string(kMaxTableDimension) + " independent variables (axes)");
  }
  std::size_t count = 1;
  std::string shape;
  for (int i = 0; i < n_axes; ++i) {
    const std::vector<double>& a = axes_[i];
    const std::string axis = "axis " + std::to_string(i);
    if (a.size() < 2) {
      Fail(name_, std::to_string(a.size()) + " breakpoints",
           axis + ": at least 2 breakpoints (axes and breakpoints are numbered from 0)");
    }
    for (std::size_t j = 0; j < a.size(); ++j) {
      if (!std::isfinite(a[j])) {
        Fail(name_, FormatNumber(a[j]),
             axis + ", breakpoint " + std::to_string(j) + ": a finite number (numbered from 0)");
      }
      if (j > 0 && !(a[j] > a[j - 1])) {
        Fail(name_, FormatNumber(a[j]),
             axis + ", breakpoint " + std::to_string(j) + ": strictly increasing breakpoints, "
                 "greater than breakpoint " + std::to_string(j - 1) + " = " +
                 FormatNumber(a[j - 1]) + " (numbered from 0)");
      }
    }
    count *= a.size();
    shape += (i > 0 ? " x " : "") + std::to_string(a.size());
  }
  if (values_.size() != count) {
    // "3 x 4 = 12 values" for a grid; one axis: "3 values, one per breakpoint" (not "3 = 3").
    Fail(name_, std::to_string(values_.size()) + " values",
         axes_.size() == 1 ? std::to_string(count) + " values, one per breakpoint"
                           : "one value per grid point: " + shape + " = " + std::to_string(count) +
                                 " values");
  }
  for (std::size_t k = 0; k < values_.size(); ++k) {
    if (!std::isfinite(values_[k])) {
      std::string index;
      std::size_t rest = k;
      std::vector<std::size_t> idx(n_axes);
      for (int i = n_axes - 1; i >= 0; --i) {
        idx[i] = rest % axes_[i].size();
        rest /= axes_[i].size();
      }
      for (int i = 0; i < n_axes; ++i) index += (i > 0 ? ", " : "") + std::to_string(idx[i]);
      Fail(name_, FormatNumber(values_[k]),
           "value " + std::to_string(k) + " (breakpoint indices " + index +
               ", numbered from 0): a finite number");
    }
  }
}

void Table::BuildHermite() {
  const int n_axes = dimension_;
  const std::size_t count = values_.size();
  const TableGrid& grid = *grid_;
  const std::size_t p = std::size_t{1} << n_axes;
  hermite_.assign(count * p, 0.0);
  for (std::size_t k = 0; k < count; ++k) hermite_[k * p] = values_[k];
  // Entry S (bit i: differentiated along axis i) = PCHIP slope operator along the lowest
  // axis of S applied to entry S without that axis (computed before, since it is smaller).
  for (std::size_t set = 1; set < p; ++set) {
    int axis = 0;
    while (!((set >> axis) & 1)) ++axis;
    const std::size_t from = set & ~(std::size_t{1} << axis);
    const std::size_t n = axes_[axis].size();
    const std::size_t st = grid.stride[axis];
    // Every grid line along `axis`: nodes whose index along `axis` is 0.
    for (std::size_t k = 0; k < count; ++k) {
      if ((k / st) % n != 0) continue;
      PchipSlopes(axes_[axis].data(), static_cast<int>(n), &hermite_[k * p + from], st * p,
                  &hermite_[k * p + set], st * p);
    }
  }
}

}  // namespace sixdof
