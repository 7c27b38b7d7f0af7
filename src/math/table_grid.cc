#include "math/table_grid.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <map>
#include <mutex>
#include <utility>

namespace sixdof {
namespace {

// Breakpoints compared bit for bit (-0.0 and 0.0 make different axes).
struct BitwiseLess {
  bool operator()(const std::vector<double>& a, const std::vector<double>& b) const {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(),
                                        [](double x, double y) {
                                          return std::bit_cast<std::uint64_t>(x) <
                                                 std::bit_cast<std::uint64_t>(y);
                                        });
  }
};

using GridKey = std::pair<int, std::array<const TableAxis*, kMaxTableDimension>>;

/// Weak references: an axis or grid lives as long as a table holds it.
template <typename Key, typename Value, typename Less = std::less<Key>>
struct Interned {
  std::map<Key, std::weak_ptr<const Value>, Less> entries;
  std::size_t inserts = 0;

  template <typename Make>
  std::shared_ptr<const Value> Get(const Key& key, Make make) {
    auto it = entries.find(key);
    if (it != entries.end()) {
      if (std::shared_ptr<const Value> alive = it->second.lock()) return alive;
    }
    std::shared_ptr<const Value> value = make();
    entries[key] = value;
    // Forget the entries no table holds any more, now and then.
    if (++inserts % 256 == 0) std::erase_if(entries, [](const auto& e) { return e.second.expired(); });
    return value;
  }
};

struct Registry {
  std::mutex mutex;
  Interned<std::vector<double>, TableAxis, BitwiseLess> axes;
  Interned<GridKey, TableGrid> grids;
};

Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

std::shared_ptr<const TableAxis> MakeAxis(const std::vector<double>& b) {
  auto axis = std::make_shared<TableAxis>();
  axis->breakpoints = b;
  axis->size = static_cast<int>(b.size());
  axis->inverse_width.resize(b.size(), 0.0);
  for (std::size_t j = 0; j + 1 < b.size(); ++j) axis->inverse_width[j] = 1.0 / (b[j + 1] - b[j]);
  return axis;
}

std::shared_ptr<const TableGrid> MakeGrid(
    const std::array<std::shared_ptr<const TableAxis>, kMaxTableDimension>& axes, int n,
    Interpolation mode) {
  auto grid = std::make_shared<TableGrid>();
  grid->dimension = n;
  grid->mode = mode;
  grid->axes = axes;
  std::size_t stride = 1;
  for (int i = n - 1; i >= 0; --i) {
    grid->stride[static_cast<std::size_t>(i)] = stride;
    stride *= static_cast<std::size_t>(axes[static_cast<std::size_t>(i)]->size);
  }
  for (int k = 0; k < (1 << n); ++k) {
    std::size_t off = 0;
    for (int i = 0; i < n; ++i) {
      if ((k >> (n - 1 - i)) & 1) off += grid->stride[static_cast<std::size_t>(i)];
    }
    grid->corner[static_cast<std::size_t>(k)] = off;
  }
  return grid;
}

}  // namespace

std::shared_ptr<const TableGrid> InternTableGrid(const std::vector<std::vector<double>>& axes,
                                                 Interpolation mode) {
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  const int n = static_cast<int>(axes.size());
  std::array<std::shared_ptr<const TableAxis>, kMaxTableDimension> interned;
  GridKey key{static_cast<int>(mode), {}};
  for (int i = 0; i < n; ++i) {
    const auto& b = axes[static_cast<std::size_t>(i)];
    interned[static_cast<std::size_t>(i)] = r.axes.Get(b, [&] { return MakeAxis(b); });
    key.second[static_cast<std::size_t>(i)] = interned[static_cast<std::size_t>(i)].get();
  }
  return r.grids.Get(key, [&] { return MakeGrid(interned, n, mode); });
}

}  // namespace sixdof
