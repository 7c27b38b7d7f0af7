// A table section's keys -> TableSpec: its CSV or MEMTAB file read, or its inline arrays
// checked by building the Table once.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "problem/table_section_input.h"
#include "sixdof/input/csv_columns.h"
#include "sixdof/input/fortran_fields.h"
#include "sixdof/input/input_file.h"
#include "sixdof/input/read_context.h"
#include "sixdof/input/value_text.h"
#include "sixdof/math/table.h"
#include "sixdof/problem/table_io.h"
#include "sixdof/problem/table_paths.h"

namespace sixdof {
namespace {

Interpolation InterpolationOf(const std::string& name) {
  return name == "monotone_cubic" ? Interpolation::kMonotoneCubic : Interpolation::kLinear;
}

std::string Join(const std::vector<std::string>& items) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) text += (i ? ", " : "") + items[i];
  return text;
}

/// The leading allowed axis names that appear as columns of the CSV header (all of them
/// when the file cannot be read: ReadTableCsv then reports the problem).
std::vector<std::string> AxesInHeader(const std::filesystem::path& path,
                                      const std::vector<std::string>& axis_names) {
  std::string text;
  try {
    text = ReadInputFile(path, "CSV table file");
  } catch (const InputError&) {
    return axis_names;  // ReadTableCsv reports it
  }
  const std::vector<std::string_view> lines = SplitLines(text);
  const std::size_t header = FindCsvHeader(lines);
  if (header == lines.size()) return axis_names;
  const std::vector<std::string> cells = SplitCsvLine(lines[header]);
  const std::set<std::string> columns(cells.begin(), cells.end());
  std::vector<std::string> axes;
  for (const std::string& name : axis_names) {
    if (!columns.count(name)) break;
    axes.push_back(name);
  }
  return axes.empty() ? axis_names : axes;
}

/// The first non-blank card at or after `card` (1-based), or 0.
int FirstCardAfter(std::string_view text, int card) {
  int number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    ++number;
    const std::string_view line = text.substr(start, end - start);
    if (number >= card && line.find_first_not_of(" \t\r") != std::string_view::npos) return number;
    start = end + 1;
  }
  return 0;
}

/// Reads one table section into a TableSpec; issues go to the scope (paths relative to it).
class SectionCommit {
 public:
  SectionCommit(const TableSectionInput& input, const std::string& section, ReadScope& scope)
      : in_(input), section_(section), scope_(scope), axis_names_(TableAxisNames(section)) {}

  void Run(TableSpec* out) {
    out->line = scope_.line();
    out->interpolation = in_.interpolation;
    out->scale = in_.scale;
    out->constant = in_.constant;
    bool any_axis = false;
    for (const std::string& name : axis_names_) any_axis |= scope_.Given(name);
    const int kinds = (in_.constant ? 1 : 0) + (in_.file.empty() ? 0 : 1) +
                      (any_axis || scope_.Given("values") ? 1 : 0);
    if (kinds != 1) {
      scope_.Issue("", "exactly one of: constant = <number>; file = \"<path>\"; or inline axes (" +
                           Join(axis_names_) + ") with values");
      return;
    }
    if (in_.constant) {
      out->source = "inline";
    } else if (!in_.file.empty()) {
      ReadFile(out);
    } else {
      ReadInline(out);
    }
  }

 private:
  /// Inline: the axes given must be a leading subset of the allowed ones.
  void ReadInline(TableSpec* out) {
    std::size_t n = 0;
    while (n < axis_names_.size() && scope_.Given(axis_names_[n])) ++n;
    for (std::size_t i = n; i < axis_names_.size(); ++i) {
      if (!scope_.Given(axis_names_[i])) continue;
      scope_.IssueAt(scope_.line(), axis_names_[i], "[...]",
                     "axes given in order " + Join(axis_names_) + " without gaps (missing " +
                         axis_names_[n] + ")");
      return;
    }
    out->source = "inline";
    out->axis_names.assign(axis_names_.begin(), axis_names_.begin() + static_cast<long>(n));
    out->axes.clear();
    for (std::size_t i = 0; i < n; ++i) out->axes.push_back(*in_.Axis(axis_names_[i]));
    out->values = in_.values;
    Check(*out);
  }

  /// Builds the Table once to check breakpoints, sizes and values.
  void Check(const TableSpec& table) {
    try {
      Table(section_, table.axes, table.values, InterpolationOf(table.interpolation));
    } catch (const InputError& error) {
      for (InputIssue issue : error.issues()) {
        if (issue.file.empty()) issue.file = scope_.context().file();
        if (issue.line == 0) issue.line = scope_.line();
        if (issue.key_path.starts_with(section_)) {  // as written in an inline [base.aero.cx]
          issue.key_path = scope_.Path("") + issue.key_path.substr(section_.size());
        }
        scope_.context().AddIssue(std::move(issue));
      }
    }
  }

  void ReadFile(TableSpec* out) {
    const ResolvedReference reference = ResolveInputReference(scope_.context().file(), in_.file);
    if (reference.refused) {
      scope_.IssueAt(scope_.line(), "file", QuoteTomlString(in_.file), *reference.refused);
      return;
    }
    const std::filesystem::path& path = reference.path;
    const bool memtab =
        in_.format == "memtab" || (in_.format.empty() && path.extension() != ".csv");
    out->source = path.string();
    try {
      const Table table = memtab ? ReadMemtab(path) : ReadCsv(path);
      if (table.dimension() == 0) return;  // an issue was recorded
      out->axes = table.axes();
      out->values = table.values();
    } catch (const InputError& error) {
      for (const InputIssue& issue : error.issues()) scope_.context().AddIssue(issue);
    }
    out->axis_names = axes_;
  }

  Table ReadMemtab(const std::filesystem::path& path) {
    const std::string text = ReadInputFile(path, "MEMTAB card file");
    int card = 1;
    Table table =
        ParseMemtabTable(text, path.string(), &card, section_, InterpolationOf(in_.interpolation));
    if (const int extra = FirstCardAfter(text, card); extra > 0) {
      scope_.IssueAt(scope_.line(), "file", QuoteTomlString(in_.file),
                     "a MEMTAB file holding one table (a section reads one; another begins on "
                     "card " + std::to_string(extra) + " of " + path.string() + ")");
      return Table();
    }
    if (table.dimension() > static_cast<int>(axis_names_.size())) {
      scope_.IssueAt(scope_.line(), "file", std::to_string(table.dimension()) + " variables",
                     "a table of at most " + std::to_string(axis_names_.size()) + " variables (" +
                         Join(axis_names_) + ")");
      return Table();
    }
    axes_.assign(axis_names_.begin(), axis_names_.begin() + table.dimension());
    return table;
  }

  Table ReadCsv(const std::filesystem::path& path) {
    axes_ = in_.axes.empty() ? AxesInHeader(path, axis_names_) : in_.axes;
    for (std::size_t i = 0; i < axes_.size(); ++i) {
      if (i >= axis_names_.size() || axes_[i] != axis_names_[i]) {
        scope_.IssueAt(scope_.line(), "axes", Join(axes_),
                       "a leading part of [" + Join(axis_names_) + "]");
        return Table();
      }
    }
    const std::string column =
        in_.value_column.empty() ? section_.substr(section_.rfind('.') + 1) : in_.value_column;
    return ReadTableCsv(path, section_, axes_, column, InterpolationOf(in_.interpolation));
  }

  const TableSectionInput& in_;
  const std::string& section_;
  ReadScope& scope_;
  std::vector<std::string> axis_names_;
  std::vector<std::string> axes_;
};

}  // namespace

const std::vector<double>* TableSectionInput::Axis(const std::string& name) const {
  if (name == "mach") return &mach;
  if (name == "total_aoa_deg") return &total_aoa_deg;
  if (name == "aero_roll_deg") return &aero_roll_deg;
  if (name == "altitude_m") return &altitude_m;
  return nullptr;
}

void CommitTableSection(const TableSectionInput& input, const std::string& section,
                        ReadScope& scope, TableSpec* out) {
  SectionCommit(input, section, scope).Run(out);
}

}  // namespace sixdof
