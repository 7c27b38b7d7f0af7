#pragma once
// Private to problem/: the table sections of a problem file ([aero.cx], ...,
// [atmosphere.density_deviation]) as schema tables. Their keys (file, format, value_column,
// axes, interpolation, scale, constant, values and the axis arrays) are read into a scratch
// object; closing the section loads its CSV or MEMTAB file (relative to the problem file),
// checks the table and stores it as a TableSpec (problem_spec.h). The resolved copy writes
// every table inline.

#include <vector>

#include "sixdof/input/schema.h"

namespace sixdof {

/// One schema table per entry of TableSections() (problem/table_paths.h), in that order.
std::vector<SchemaTable> ProblemTableSections();
/// The aero.* sections, for an [[upper_stage]] item (UpperStageSpec).
std::vector<SchemaTable> UpperStageTableSections();

}  // namespace sixdof
