#include "problem/table_section_schema.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "problem/table_section_input.h"
#include "sixdof/input/read_context.h"
#include "sixdof/input/schema_builders.h"
#include "sixdof/input/value_text.h"
#include "sixdof/problem/table_paths.h"

namespace sixdof {
namespace {

using In = TableSectionInput;

/// The keys of a table section whose arguments are `axes` (a prefix is used).
Schema ItemSchema(const std::vector<std::string>& axes) {
  Schema schema = SchemaOf<In>("table section", {});
  schema.keys = {
      Key<&In::file>("file", "", "a CSV or MEMTAB file, relative to the problem file")
          .DefaultDoc("none"),
      Key<&In::format>("format", "", "file format; default: csv for a .csv file, else memtab")
          .Allow({"csv", "memtab"})
          .DefaultDoc("from the file name"),
      Key<&In::value_column>("value_column", "", "csv: the value column")
          .DefaultDoc("the section's last name (cx, ...)"),
      Key<&In::axes>("axes", "", "csv: the argument columns, a leading part of the arguments")
          .DefaultDoc("the leading arguments in the header"),
      Key<&In::interpolation>("interpolation", "",
                              "linear (FROMRA: multilinear, linear extrapolation) or "
                              "monotone_cubic (C1)")
          .Allow({"linear", "monotone_cubic"}),
      Key<&In::scale>("scale", "", "a factor on the whole table"),
      Key<&In::constant>("constant", "", "the value everywhere, instead of a table"),
      Key<&In::values>("values", "", "inline: every grid value, the last argument varying fastest")
          .Kind(ValueKind::kNumberGrid)
          .DefaultDoc("none"),
  };
  const auto axis_key = [](const std::string& name) -> SchemaKey {
    if (name == "mach") return Key<&In::mach>(name, "", "inline: Mach breakpoints");
    if (name == "total_aoa_deg") {
      return Key<&In::total_aoa_deg>(name, "deg", "inline: alpha_bar breakpoints");
    }
    if (name == "aero_roll_deg") {
      return Key<&In::aero_roll_deg>(name, "deg",
                                     "inline: theta' breakpoints (cy, cz, cl, cm, cn only)");
    }
    return Key<&In::altitude_m>(name, "m", "inline: altitude breakpoints");
  };
  for (const std::string& axis : axes) {
    schema.keys.push_back(axis_key(axis).DefaultDoc("none"));
  }
  return schema;
}

const Schema& SchemaForAxes(const std::vector<std::string>& axes) {
  static const Schema two = ItemSchema({"mach", "total_aoa_deg"});
  static const Schema three = ItemSchema({"mach", "total_aoa_deg", "aero_roll_deg"});
  static const Schema altitude = ItemSchema({"altitude_m"});
  if (axes.size() == 3) return three;
  return axes.front() == "mach" ? two : altitude;
}

void* OpenSection(void*, const SchemaTable&, ReadScope& scope) {
  return &scope.context().Scratch<In>(scope.prefix());
}

template <class Owner>
void CloseSection(void* object, const SchemaTable& table, ReadScope& scope) {
  Owner& spec = *static_cast<Owner*>(object);
  CommitTableSection(scope.context().Scratch<In>(scope.prefix()), table.path, scope,
                     &TableFor(spec, table.path));
}

std::string NumberList(const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) text += (i % 8 == 0) ? ",\n  " : ", ";
    text += FormatDouble(values[i]);
  }
  return text + "]";
}

/// A table section written inline (data read from files included), so the resolved problem
/// needs no other file.
template <class Owner>
std::string WriteSection(const void* object, const SchemaTable& section, std::string_view prefix) {
  const TableSpec* table = FindTable(*static_cast<const Owner*>(object), section.path);
  if (table == nullptr) return "";
  std::string text(1, '\n');  // (not "\n" + ...: a false -Wrestrict of GCC 12)
  text += section.Header(prefix) + "\n";
  if (!table->source.empty() && table->source != "inline") {
    text += FormatCommentLine("Read from " + table->source);
  }
  text += "interpolation = " + QuoteTomlString(table->interpolation) + "\n";
  text += "scale = " + FormatDouble(table->scale) + "\n";
  if (table->constant) return text + "constant = " + FormatDouble(*table->constant) + "\n";
  for (std::size_t i = 0; i < table->axes.size(); ++i) {
    text += table->axis_names[i] + " = " + NumberList(table->axes[i]) + "\n";
  }
  return text + "values = " + NumberList(table->values) + "\n";
}

bool SameDouble(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) ||
         std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool SameList(const std::vector<double>& a, const std::vector<double>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), SameDouble);
}

/// The same data as far as the file can tell (where it was read from aside).
template <class Owner>
bool SameSection(const void* a, const void* b, const SchemaTable& section) {
  const TableSpec* x = FindTable(*static_cast<const Owner*>(a), section.path);
  const TableSpec* y = FindTable(*static_cast<const Owner*>(b), section.path);
  if (x == nullptr || y == nullptr) return x == y;
  return x->axis_names == y->axis_names &&
         std::equal(x->axes.begin(), x->axes.end(), y->axes.begin(), y->axes.end(), SameList) &&
         SameList(x->values, y->values) && x->constant.has_value() == y->constant.has_value() &&
         (!x->constant || SameDouble(*x->constant, *y->constant)) &&
         x->interpolation == y->interpolation && SameDouble(x->scale, y->scale);
}

template <class Owner>
std::vector<SchemaTable> TableSectionsOf(bool aero_only) {
  std::vector<SchemaTable> tables;
  for (const std::string& path : TableSections()) {
    if (aero_only && !path.starts_with("aero.")) continue;
    SchemaTable table;
    table.path = path;
    table.kind = TableKind::kSection;
    table.doc = "a tabulated function: a constant, inline arrays, or a CSV or MEMTAB file";
    table.doc_name = path.starts_with("aero.") ? "aero.<coefficient>" : "";
    table.schema = &SchemaForAxes(TableAxisNames(path));
    table.open = &OpenSection;
    table.close = &CloseSection<Owner>;
    table.write = &WriteSection<Owner>;
    table.same = &SameSection<Owner>;
    tables.push_back(std::move(table));
  }
  return tables;
}

}  // namespace

std::vector<SchemaTable> ProblemTableSections() { return TableSectionsOf<ProblemSpec>(false); }

std::vector<SchemaTable> UpperStageTableSections() {
  return TableSectionsOf<UpperStageSpec>(true);
}

}  // namespace sixdof
