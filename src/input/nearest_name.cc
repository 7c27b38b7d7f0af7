#include "sixdof/input/nearest_name.h"

#include <algorithm>
#include <cstdint>
#include <string>

namespace sixdof {
namespace {

/// Optimal-string-alignment distance: insertions, deletions, substitutions and swaps of
/// adjacent characters ("modle" -> "model" is 1).
std::size_t EditDistance(std::string_view a, std::string_view b) {
  const std::size_t columns = b.size() + 1;
  std::vector<std::size_t> d((a.size() + 1) * columns);
  auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * columns + j]; };
  for (std::size_t i = 0; i <= a.size(); ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= b.size(); ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
      }
    }
  }
  return at(a.size(), b.size());
}

}  // namespace

std::optional<std::string_view> NearestName(std::string_view name,
                                            const std::vector<std::string_view>& candidates) {
  // A candidate whose length differs from the name's by more than the distance accepted
  // below cannot be the answer (the distance is at least that difference): skipped, so that
  // a long unknown name (a fuzzed header cell of 8 kB) costs no distance matrix.
  const std::size_t accepted = 1 + name.size() / 5;
  std::optional<std::string_view> best;
  std::size_t best_distance = SIZE_MAX;
  for (std::string_view candidate : candidates) {
    const std::size_t length_difference = name.size() > candidate.size()
                                              ? name.size() - candidate.size()
                                              : candidate.size() - name.size();
    if (length_difference > accepted) continue;
    const std::size_t distance = EditDistance(name, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  if (best && best_distance <= accepted) return best;
  // A truncated or extended name ("mass" for "mass_kg"): the first such candidate.
  for (std::string_view candidate : candidates) {
    const std::string_view shorter = name.size() < candidate.size() ? name : candidate;
    const std::string_view longer = name.size() < candidate.size() ? candidate : name;
    if (shorter.size() >= 3 && longer.starts_with(shorter)) return candidate;
  }
  return std::nullopt;
}

}  // namespace sixdof
