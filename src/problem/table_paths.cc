#include "sixdof/problem/table_paths.h"

#include <algorithm>

#include "sixdof/core/error.h"
#include "sixdof/vehicle/nol_aero.h"

namespace sixdof {
namespace {

constexpr std::string_view kDensityDeviation = "atmosphere.density_deviation";

/// Splits "<section>.<leaf>" at the last dot.
std::pair<std::string_view, std::string_view> SplitLeaf(std::string_view path) {
  const auto dot = path.rfind('.');
  if (dot == std::string_view::npos) return {path, {}};
  return {path.substr(0, dot), path.substr(dot + 1)};
}

bool IsTableSection(std::string_view section) {
  const auto& all = TableSections();
  return std::find(all.begin(), all.end(), section) != all.end();
}

}  // namespace

const std::vector<std::string>& TableSections() {
  static const std::vector<std::string> sections = [] {
    std::vector<std::string> s;
    for (int c = 0; c < kNumNolCoefficients; ++c) s.push_back(std::string("aero.") + NolCoefficientName(c));
    s.emplace_back(kDensityDeviation);
    return s;
  }();
  return sections;
}

std::vector<std::string> TableAxisNames(std::string_view section) {
  if (section == kDensityDeviation) return {"altitude_m"};
  for (int c = 0; c < kNumNolCoefficients; ++c) {
    if (section == std::string("aero.") + NolCoefficientName(c)) {
      if (NolCoefficientIsRollDependent(c)) return {"mach", "total_aoa_deg", "aero_roll_deg"};
      return {"mach", "total_aoa_deg"};
    }
  }
  return {};
}

const TableSpec* FindTable(const ProblemSpec& spec, std::string_view section) {
  if (section == kDensityDeviation) {
    return spec.atmosphere.density_deviation ? &*spec.atmosphere.density_deviation : nullptr;
  }
  if (!section.starts_with("aero.")) return nullptr;
  const auto it = spec.aero.tables.find(std::string(section.substr(5)));
  return it == spec.aero.tables.end() ? nullptr : &it->second;
}

TableSpec& TableFor(ProblemSpec& spec, std::string_view section) {
  if (section == kDensityDeviation) {
    if (!spec.atmosphere.density_deviation) spec.atmosphere.density_deviation.emplace();
    return *spec.atmosphere.density_deviation;
  }
  return spec.aero.tables[std::string(section.substr(5))];
}

const TableSpec* FindTable(const UpperStageSpec& stage, std::string_view section) {
  if (!section.starts_with("aero.")) return nullptr;
  const auto it = stage.aero.tables.find(std::string(section.substr(5)));
  return it == stage.aero.tables.end() ? nullptr : &it->second;
}

TableSpec& TableFor(UpperStageSpec& stage, std::string_view section) {
  return stage.aero.tables[std::string(section.substr(5))];
}

bool IsTableScalarPath(std::string_view path) {
  const auto [section, leaf] = SplitLeaf(path);
  return ((leaf == "scale" || leaf == "constant") && IsTableSection(section)) ||
         ParseTableValuePath(path).has_value();
}

std::optional<std::pair<std::string, std::size_t>> ParseTableValuePath(std::string_view path) {
  const auto [section, leaf] = SplitLeaf(path);
  constexpr std::string_view kPrefix = "values[";
  if (!leaf.starts_with(kPrefix) || !leaf.ends_with(']') || !section.starts_with("aero.") ||
      !IsTableSection(section)) {
    return std::nullopt;
  }
  const std::string_view digits = leaf.substr(kPrefix.size(), leaf.size() - kPrefix.size() - 1);
  if (digits.empty() || digits.size() > 9) return std::nullopt;
  std::size_t k = 0;
  for (const char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
    k = 10 * k + static_cast<std::size_t>(c - '0');
  }
  return std::make_pair(std::string(section), k);
}

std::string TableValuePath(std::string_view section, std::size_t k) {
  return std::string(section) + ".values[" + std::to_string(k) + "]";
}

namespace {
const std::string& SourceOf(const ProblemSpec& spec) { return spec.source_file; }
const std::string& SourceOf(const UpperStageSpec&) {
  static const std::string none;
  return none;
}
}  // namespace

template <class Owner>
std::optional<double> GetTableScalar(const Owner& spec, std::string_view path) {
  if (const auto node = ParseTableValuePath(path)) {
    const TableSpec* table = FindTable(spec, node->first);
    if (table == nullptr || node->second >= table->values.size()) return std::nullopt;
    return table->values[node->second];
  }
  const auto [section, leaf] = SplitLeaf(path);
  const TableSpec* table = FindTable(spec, section);
  if (table == nullptr) return std::nullopt;
  if (leaf == "scale") return table->scale;
  return table->constant;
}

template <class Owner>
void SetTableScalar(Owner& spec, std::string_view path, double value) {
  if (const auto node = ParseTableValuePath(path)) {
    const TableSpec* existing = FindTable(spec, node->first);
    const std::size_t n = existing == nullptr ? 0 : existing->values.size();
    if (node->second >= n) {
      throw InputError(InputIssue{SourceOf(spec), std::string(path), 0, std::to_string(value),
                                  n == 0 ? "a tabulated [" + node->first + "] in the problem"
                                         : "an index from 0 to " + std::to_string(n - 1) +
                                               " into the " + std::to_string(n) + " values of [" +
                                               node->first + "]"});
    }
    TableFor(spec, node->first).values[node->second] = value;
    return;
  }
  const auto [section, leaf] = SplitLeaf(path);
  if (leaf == "scale") {
    const TableSpec* existing = FindTable(spec, section);
    if (existing == nullptr) {
      throw InputError(InputIssue{SourceOf(spec), std::string(path), 0, std::to_string(value),
                                  "a table [" + std::string(section) + "] in the problem to scale"});
    }
    TableFor(spec, section).scale = value;
    return;
  }
  TableSpec& table = TableFor(spec, section);
  if (!table.axes.empty()) {
    throw InputError(InputIssue{SourceOf(spec), std::string(path), table.line, std::to_string(value),
                                "a coefficient given as a constant (this one is a table; use " +
                                    std::string(section) + ".scale)"});
  }
  if (table.source.empty()) table.source = "inline";
  table.constant = value;
}

template std::optional<double> GetTableScalar(const ProblemSpec&, std::string_view);
template std::optional<double> GetTableScalar(const UpperStageSpec&, std::string_view);
template void SetTableScalar(ProblemSpec&, std::string_view, double);
template void SetTableScalar(UpperStageSpec&, std::string_view, double);

}  // namespace sixdof
