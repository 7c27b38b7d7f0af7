#pragma once
// Private to problem/: reads problem scalars for BuildScenario, substituting seeded ones
// (build_scenario.h ParameterSeeds), and remembers which seeds were used.

#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sixdof/core/error.h"
#include "sixdof/core/scalar.h"
#include "sixdof/math/table.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/table_paths.h"
#include "sixdof/vehicle/nol_aero.h"

namespace sixdof {

/// Reads problem scalars, substituting seeded ones, and remembers which seeds were used.
template <typename T>
class ScalarSource {
 public:
  ScalarSource(const ParameterSeeds<T>& seeds, std::string file)
      : seeds_(seeds), file_(std::move(file)) {}
  T operator()(std::string_view path, double value) {
    const auto it = seeds_.find(path);
    if (it == seeds_.end()) return T(value);
    used_.insert(std::string(path));
    return it->second;
  }
  /// The seeded "<section>.values[k]" of a tabulated coefficient, as node deltas (seed minus
  /// the tabulated value). Only linear tables are linear in their values.
  std::vector<NolNodeDelta<T>> NodeDeltas(const std::string& section, const TableSpec& t) {
    std::vector<NolNodeDelta<T>> deltas;
    const std::string prefix = section + ".values[";
    for (auto it = seeds_.lower_bound(prefix);
         it != seeds_.end() && std::string_view(it->first).starts_with(prefix); ++it) {
      // (An upper stage's "upper_stage[j].aero.cx.values[k]": the path after its prefix.)
      const std::size_t aero = section.find("aero.");
      const auto node = ParseTableValuePath(
          std::string_view(it->first).substr(aero == std::string::npos ? 0 : aero));
      if (!node || node->second >= t.values.size()) continue;  // reported by CheckAllUsed
      if (t.interpolation != "linear") {
        throw InputError(InputIssue{file_, it->first, t.line, t.interpolation,
                                    "a table with interpolation = \"linear\" to fit one of its "
                                    "values (a monotone cubic is not linear in its values; fit " +
                                        section + ".scale instead)"});
      }
      std::vector<double> unit(t.values.size(), 0.0);
      unit[node->second] = 1.0;
      deltas.push_back({std::make_shared<const Table>(it->first, t.axes, std::move(unit)),
                        it->second - T(t.values[node->second])});
      used_.insert(it->first);
    }
    return deltas;
  }
  void CheckAllUsed(const std::string& file) const {
    std::vector<InputIssue> issues;
    for (const auto& [path, value] : seeds_) {
      if (used_.count(path) == 0) {
        issues.push_back({file, path, 0, std::to_string(Value(value)),
                          "a problem scalar that this problem uses (it would have no effect)"});
      }
    }
    if (!issues.empty()) throw InputError(issues);
  }

 private:
  const ParameterSeeds<T>& seeds_;
  std::string file_;  ///< for messages
  std::set<std::string, std::less<>> used_;
};

}  // namespace sixdof
