#pragma once
// Private: one set of arguments shared by many tables (math/table.h). TableArguments holds the
// argument values and the points located for them on the last few grids; a table on one of
// those grids (the same grid object: the same breakpoints and mode) is interpolated at once,
// a table on a new grid is located first, copying the axes it shares with a grid already
// located. So a model with twelve coefficient tables on two grids, (M, alpha_bar) and
// (M, alpha_bar, theta'), searches each argument once per evaluation, and any mix of grids
// stays correct.

#include <array>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <span>
#include <type_traits>

#include "sixdof/math/table.h"

namespace sixdof {

template <typename T, std::size_t K>
class TableArguments {
 public:
  explicit TableArguments(const std::array<T, K>& x) : x_(x) {}
  TableArguments(const TableArguments&) = delete;
  TableArguments& operator=(const TableArguments&) = delete;

  /// The table at the first dimension() arguments, bit for bit Table::Evaluate; a table with
  /// more axes than arguments is a programming error and aborts (as Evaluate does).
  T Evaluate(const Table& table) {
    const TableGrid* grid = table.grid();
    for (int s = 0; s < used_; ++s) {
      if (slots_[static_cast<std::size_t>(s)].point.grid == grid) {
        return table.Interpolate(slots_[static_cast<std::size_t>(s)].point);
      }
    }
    const int n = table.dimension();
    if (n > static_cast<int>(K)) std::abort();
    const bool first_use = used_ < kSlots;  // slots are taken in order, then reused in turn
    const int s = first_use ? used_++ : (next_++ % kSlots);
    // Constructed on first use, default-initialized (Locate sets every field it reads): a
    // value-initialized Jet point is 0.6 kB of zeros.
    if (first_use) new (&slots_[static_cast<std::size_t>(s)].point) GridPoint<T>;
    GridPoint<T>& slot = slots_[static_cast<std::size_t>(s)].point;
    const GridPoint<T>* reuse =
        s > 0 ? &slots_[0].point : (used_ > 1 ? &slots_[1].point : nullptr);
    table.Locate(std::span<const T>(x_.data(), static_cast<std::size_t>(n)), &slot, reuse);
    return table.Interpolate(slot);
  }

 private:
  static_assert(std::is_trivially_destructible_v<GridPoint<T>>);
  static constexpr int kSlots = 3;
  union Slot {
    Slot() {}
    GridPoint<T> point;
  };
  const std::array<T, K>& x_;
  std::array<Slot, kSlots> slots_;
  int used_ = 0;
  int next_ = 0;
};

}  // namespace sixdof
