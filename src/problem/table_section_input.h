#pragma once
// Private to problem/: the keys of one table section as written, before its file is read.

#include <optional>
#include <string>
#include <vector>

#include "sixdof/core/error.h"
#include "sixdof/problem/problem_spec.h"

namespace sixdof {

class ReadScope;

/// [aero.cx] (or another table section) as written.
struct TableSectionInput {
  std::string file;
  std::string format;
  std::string value_column;
  std::vector<std::string> axes;  ///< the CSV columns of the arguments
  std::string interpolation = "linear";
  double scale = 1.0;
  std::optional<double> constant;
  std::vector<double> values;
  std::vector<double> mach;
  std::vector<double> total_aoa_deg;
  std::vector<double> aero_roll_deg;
  std::vector<double> altitude_m;

  /// The inline breakpoints of an argument by name (nullptr for an unknown name).
  const std::vector<double>* Axis(const std::string& name) const;
};

/// Builds the TableSpec of `section` from its keys (which keys were given is the scope's),
/// reading its file relative to the file being read; issues go to the scope. `line` is the
/// section's line.
void CommitTableSection(const TableSectionInput& input, const std::string& section,
                        ReadScope& scope, TableSpec* out);

}  // namespace sixdof
