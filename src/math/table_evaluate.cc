// Table evaluation (math/table.h): Locate per axis, then Interpolate over the cell's corners.
// Evaluate is the two in sequence, so a lookup through shared located points
// (math/table_arguments.h) gives the same bits as Evaluate.

#include <cstdlib>

#include "sixdof/core/scalar.h"
#include "sixdof/math/table.h"
#include "math/table_grid.h"

namespace sixdof {

namespace {

template <typename T>
void LocateOnAxis(const TableAxis& a, Interpolation mode, const T& x, AxisPoint<T>* point) {
  const double* b = a.breakpoints.data();
  const int n = a.size;
  const double xv = Value(x);
  if (mode == Interpolation::kLinear) {
    const int j = FindCell(b, n, xv);
    point->cell = j;
    point->w[0] = (x - b[j]) * a.inverse_width[static_cast<std::size_t>(j)];
    return;
  }
  // The 4 Hermite weights: (lower node value, lower node slope, upper node value, upper node
  // slope); outside the grid the end node's value and slope, linearly continued.
  std::array<T, 4>& w = point->w;
  if (xv < b[0]) {
    point->cell = 0;
    w = {T(1.0), x - b[0], T(0.0), T(0.0)};
  } else if (xv > b[n - 1]) {
    point->cell = n - 2;
    w = {T(0.0), T(0.0), T(1.0), x - b[n - 1]};
  } else {
    const int j = FindCell(b, n, xv);
    point->cell = j;
    const double h = b[j + 1] - b[j];
    const T t = (x - b[j]) * a.inverse_width[static_cast<std::size_t>(j)];
    // The cubic Hermite basis at t in double, and through t (a Jet) by its derivative with
    // respect to t (ChainRule): the same values as Jet arithmetic, a quarter of its work.
    const double tv = Value(t), u = 1.0 - tv, tt = tv * tv, uu = u * u;
    w[0] = ChainRule((1.0 + 2.0 * tv) * uu, -6.0 * tv * u, t);
    w[1] = ChainRule((h * tv) * uu, h * u * (1.0 - 3.0 * tv), t);
    w[2] = ChainRule(tt * (3.0 - 2.0 * tv), 6.0 * tv * u, t);
    w[3] = ChainRule(-(h * tt) * u, -h * tv * (2.0 - 3.0 * tv), t);
  }
}

}  // namespace

template <typename T>
void Table::Locate(std::span<const T> x, GridPoint<T>* point, const GridPoint<T>* reuse) const {
  if (dimension_ == 0 || static_cast<int>(x.size()) != dimension_) std::abort();
  const TableGrid& g = *grid_;
  const TableGrid* other = reuse != nullptr ? reuse->grid : nullptr;
  point->grid = &g;
  point->base = 0;
  for (int i = 0; i < dimension_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    AxisPoint<T>& p = point->axis[k];
    if (other != nullptr && i < other->dimension && other->mode == g.mode &&
        other->axes[k] == g.axes[k]) {
      const AxisPoint<T>& r = reuse->axis[k];
      p.cell = r.cell;
      if (g.mode == Interpolation::kLinear) {
        p.w[0] = r.w[0];  // the only weight set (a point may be default-initialized)
      } else {
        p.w = r.w;
      }
    } else {
      LocateOnAxis(*g.axes[k], g.mode, x[k], &p);
    }
    point->base += static_cast<std::size_t>(p.cell) * g.stride[k];
  }
}

template <typename T, int N>
T Table::InterpolateLinear(const GridPoint<T>& p) const {
  const std::size_t* corner = grid_->corner.data();
  const double* v = values_.data() + p.base;
  constexpr int kHalf = 1 << (N - 1);
  const T& t_last = p.axis[N - 1].w[0];
  T c[kHalf];
  for (int m = 0; m < kHalf; ++m) {
    const double a = v[corner[2 * m]];
    const double b = v[corner[2 * m + 1]];
    c[m] = a + t_last * (b - a);
  }
  for (int i = N - 2; i >= 0; --i) {
    const T& t = p.axis[static_cast<std::size_t>(i)].w[0];
    for (int m = 0; m < (1 << i); ++m) c[m] = c[2 * m] + t * (c[2 * m + 1] - c[2 * m]);
  }
  return c[0];
}

template <typename T, int N>
T Table::InterpolateCubic(const GridPoint<T>& p) const {
  const std::size_t* stride = grid_->stride.data();
  constexpr int kP = 1 << N;               // nodal data per grid node
  constexpr int kFirst = 1 << (2 * N - 2);  // entries left after reducing the last axis
  const double* h = hermite_.data() + p.base * kP;
  const std::size_t up_last = stride[N - 1] * kP;
  constexpr std::size_t kSlopeLast = std::size_t{1} << (N - 1);
  const std::array<T, 4>& w_last = p.axis[N - 1].w;
  T acc[kFirst];
  // Entry m encodes (node side, derivative flag) of axes 0..N-2, two bits per axis, axis 0 most
  // significant.
  for (int m = 0; m < kFirst; ++m) {
    std::size_t off = 0;
    for (int i = 0; i < N - 1; ++i) {
      const int q = (m >> (2 * (N - 2 - i))) & 3;
      off += (q >> 1) * stride[i] * kP + (static_cast<std::size_t>(q & 1) << i);
    }
    const double* d = h + off;
    acc[m] = d[0] * w_last[0] + d[kSlopeLast] * w_last[1] + d[up_last] * w_last[2] +
             d[up_last + kSlopeLast] * w_last[3];
  }
  for (int i = N - 2; i >= 0; --i) {
    const std::array<T, 4>& w = p.axis[static_cast<std::size_t>(i)].w;
    for (int m = 0; m < (1 << (2 * i)); ++m) {
      acc[m] = acc[4 * m] * w[0] + acc[4 * m + 1] * w[1] + acc[4 * m + 2] * w[2] +
               acc[4 * m + 3] * w[3];
    }
  }
  return acc[0];
}

template <typename T>
T Table::Interpolate(const GridPoint<T>& p) const {
  if (p.grid != grid_.get()) std::abort();
  static_assert(kMaxTableDimension == 4, "extend the dispatch below");
  if (mode_ == Interpolation::kLinear) {
    switch (dimension_) {
      case 1: return InterpolateLinear<T, 1>(p);
      case 2: return InterpolateLinear<T, 2>(p);
      case 3: return InterpolateLinear<T, 3>(p);
      default: return InterpolateLinear<T, 4>(p);
    }
  }
  switch (dimension_) {
    case 1: return InterpolateCubic<T, 1>(p);
    case 2: return InterpolateCubic<T, 2>(p);
    case 3: return InterpolateCubic<T, 3>(p);
    default: return InterpolateCubic<T, 4>(p);
  }
}

template <typename T>
T Table::Evaluate(std::span<const T> x) const {
  GridPoint<T> point;
  Locate(x, &point);
  return Interpolate(point);
}

#define SIXDOF_INSTANTIATE_TABLE(T)                                            \
  template void Table::Locate<T>(std::span<const T>, GridPoint<T>*, const GridPoint<T>*) const; \
  template T Table::Interpolate<T>(const GridPoint<T>&) const;                 \
  template T Table::Evaluate<T>(std::span<const T>) const;
SIXDOF_INSTANTIATE_TABLE(double)
SIXDOF_INSTANTIATE_TABLE(Jet)

}  // namespace sixdof
