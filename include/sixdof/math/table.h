#pragma once
// A function of N variables (1 <= N <= kMaxTableDimension) tabulated on a rectilinear grid:
// the aerodynamic coefficient tables of MEMTAB/FROMRA (NOLTR 64-225, Appendix A items 7, 9).
//
// Data stay double. The cell along each axis is found from the value part of the argument
// (a branch-free search); derivatives flow through T arithmetic (chain rule), so a Jet
// argument gives the exact derivative of the piecewise interpolant.
//
// Interpolation::kLinear is FROMRA: multilinear interpolation inside the grid, linear
// extrapolation outside (the end cell's slope continued), i.e. 2^N - 1 linear interpolations.
// The result is continuous; its first derivative jumps at breakpoints.
//
// Interpolation::kMonotoneCubic is a C1 mode for optimizers and fits. Along each axis the
// nodal slopes are the Fritsch-Carlson / PCHIP slopes (Fritsch & Butland's weighted harmonic
// mean of the neighbouring secants, zero at a local extremum; the shape-preserving one-sided
// three-point formula at the ends; the secant for a 2-point axis). The N-D interpolant is the
// tensor-product cubic Hermite interpolant whose nodal data (the value, the N first partials and
// every mixed partial) are obtained by applying that 1-D slope operator axis by axis on the
// grid. Consequences:
//   - it reproduces the data at the nodes and is C1 everywhere (also across cell faces);
//   - along every grid line it IS the 1-D monotone PCHIP interpolant: monotone on monotone
//     data, no overshoot of the neighbouring data;
//   - for separable data f(x) g(y) it is exactly PCHIP(f) * PCHIP(g);
//   - it reproduces multilinear functions exactly (inside and outside the grid);
//   - off the grid lines of an N >= 2 table monotonicity is not guaranteed in general;
//   - outside the grid, along each axis, it continues linearly with the end node's slope (so it
//     stays C1 across the end breakpoint).
//
// Evaluation allocates nothing and throws nothing. Calling it with a span whose size is not
// dimension() is a programming error and aborts.
//
// Tables on one grid share their cell searches: Evaluate is Locate (the cell and the weights
// along every axis: a GridPoint) followed by Interpolate, and tables with the same breakpoints
// and mode hold the same grid (grids are interned at construction), so a model with many
// coefficient tables on one grid locates its arguments once (src/math/table_arguments.h).

#include <array>
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace sixdof {

enum class Interpolation {
  kLinear,         ///< FROMRA: multilinear, linear extrapolation
  kMonotoneCubic,  ///< C1 tensor-product monotone (PCHIP) cubic Hermite, linear extrapolation
};

/// Largest number of independent variables of a Table (stack arrays are sized by it).
inline constexpr int kMaxTableDimension = 4;

struct TableGrid;  // private (src/math/table_grid.h)

/// An argument located on one axis of a grid: its cell and the weights along that axis
/// (kLinear: w[0], the fraction of the cell, the others unset; kMonotoneCubic: the Hermite
/// weights of the lower value, lower slope, upper value and upper slope).
template <typename T>
struct AxisPoint {
  int cell = 0;
  std::array<T, 4> w;
};

/// A point located on a grid (Table::Locate): valid for every table with that grid().
template <typename T>
struct GridPoint {
  const TableGrid* grid = nullptr;
  std::size_t base = 0;  ///< offset of the cell's lower corner in the row-major values
  std::array<AxisPoint<T>, kMaxTableDimension> axis;
};

class Table {
 public:
  /// An empty table (dimension 0); Evaluate must not be called on it.
  Table() = default;

  /// `axes[i]` are the breakpoints of variable i; `values` in row-major order, the LAST axis
  /// varying fastest (MEMTAB's block order). Throws InputError (key_path = name) naming the
  /// axis and the index of the first offending breakpoint or value unless: 1 <= axes.size() <=
  /// kMaxTableDimension; every axis has >= 2 finite, strictly increasing breakpoints;
  /// values.size() is the product of the axis sizes; all values are finite.
  Table(std::string name, std::vector<std::vector<double>> axes, std::vector<double> values,
        Interpolation mode = Interpolation::kLinear);

  /// The function at x (x.size() == dimension()); T is double or Jet.
  template <typename T>
  T Evaluate(std::span<const T> x) const;

  template <typename T>
  T Evaluate(const T& x0) const {
    return Evaluate(std::span<const T>(&x0, 1));
  }
  template <typename T>
  T Evaluate(const T& x0, const T& x1) const {
    const std::array<T, 2> x{x0, x1};
    return Evaluate(std::span<const T>(x));
  }
  template <typename T>
  T Evaluate(const T& x0, const T& x1, const T& x2) const {
    const std::array<T, 3> x{x0, x1, x2};
    return Evaluate(std::span<const T>(x));
  }

  /// Locates x (x.size() == dimension()) on the grid. `reuse`, when not null, is a point of
  /// the same x on another grid: its axes that this grid shares are copied, not searched.
  template <typename T>
  void Locate(std::span<const T> x, GridPoint<T>* point,
              const GridPoint<T>* reuse = nullptr) const;

  /// The function at a point located on this table's grid (point.grid == grid(), else abort).
  /// Evaluate(x) is Interpolate(Locate(x)), bit for bit.
  template <typename T>
  T Interpolate(const GridPoint<T>& point) const;

  /// Identity of the grid: equal for two tables exactly when their breakpoints (bit for bit)
  /// and interpolation modes are equal.
  const TableGrid* grid() const { return grid_.get(); }

  const std::string& name() const { return name_; }
  int dimension() const { return dimension_; }
  bool empty() const { return dimension_ == 0; }
  const std::vector<std::vector<double>>& axes() const { return axes_; }
  const std::vector<double>& values() const { return values_; }
  Interpolation mode() const { return mode_; }

 private:
  void Validate() const;
  void BuildHermite();
  template <typename T, int N>
  T InterpolateLinear(const GridPoint<T>& p) const;
  template <typename T, int N>
  T InterpolateCubic(const GridPoint<T>& p) const;

  std::string name_;
  std::vector<std::vector<double>> axes_;
  std::vector<double> values_;
  Interpolation mode_ = Interpolation::kLinear;
  int dimension_ = 0;

  std::shared_ptr<const TableGrid> grid_;  // interned: breakpoints, strides, corners
  // kMonotoneCubic: per grid node, 2^N numbers: entry S (bit i set = differentiated along axis
  // i) is the mixed partial d^|S| f / prod_{i in S} dx_i at the node.
  std::vector<double> hermite_;
};

}  // namespace sixdof
