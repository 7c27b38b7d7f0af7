#pragma once
// Private: the grid of a Table (math/table.h), interned. Every table with the same breakpoints
// (bit for bit) on every axis and the same interpolation mode holds the same TableGrid, so
// that a point located on one table's grid (GridPoint) serves all of them after a pointer
// comparison (math/table_arguments.h); axes are interned too, so grids that share an axis
// share its search.

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "sixdof/math/table.h"

namespace sixdof {

struct TableAxis {
  std::vector<double> breakpoints;    ///< strictly increasing, >= 2
  std::vector<double> inverse_width;  ///< 1 / (b[j+1] - b[j]) per cell (last entry 0)
  int size = 0;                       ///< breakpoints.size()
};

struct TableGrid {
  int dimension = 0;
  Interpolation mode = Interpolation::kLinear;
  std::array<std::shared_ptr<const TableAxis>, kMaxTableDimension> axes;
  std::array<std::size_t, kMaxTableDimension> stride{};  ///< in the row-major values
  /// Offsets of the 2^N cell corners: bit (N-1-i) of k selects the upper breakpoint of axis i,
  /// so the last axis is bit 0 and pairs (2m, 2m+1) differ in the last axis only.
  std::array<std::size_t, (1 << kMaxTableDimension)> corner{};
};

/// The one grid of these (validated) axes and mode alive in the process, made if none is.
/// Thread-safe; called at table construction only.
std::shared_ptr<const TableGrid> InternTableGrid(const std::vector<std::vector<double>>& axes,
                                                 Interpolation mode);

/// Cell j in [0, n-2] of strictly increasing breakpoints b[0..n-1] used for x: the one with
/// b[j] <= x < b[j+1] inside, the first/last one outside (and the first one for NaN).
/// Short axes (the usual aerodynamic tables): count the interior breakpoints <= x, which has no
/// chain of dependent loads and no branch to mispredict (faster than bisection up to a few
/// dozen breakpoints); longer axes: branch-free binary search over b[0..n-2].
inline int FindCell(const double* b, int n, double x) {
  if (n <= 16) {
    int j = 0;
    for (int k = 1; k < n - 1; ++k) j += (b[k] <= x);
    return j;
  }
  const double* lo = b;
  int len = n - 1;
  while (len > 1) {
    const int half = len / 2;
    lo = (lo[half] <= x) ? lo + half : lo;
    len -= half;
  }
  return static_cast<int>(lo - b);
}

}  // namespace sixdof
