#pragma once
// The optimization file (optimize.toml) as a schema of the input machinery (input/schema.h):
// [optimization], [solver], [solver.options], [[variables]], [[objective]] (or one
// [objective]), [[constraints]] and the inline base problem [base.*]. LoadOptimization
// (optimization/load_optimization.h) reads through it; problems/optimize/FORMAT.md's key
// tables are generated from it (input/format_page.h); FormatResolvedOptimization writes it
// back.

#include <string>

#include "sixdof/input/read_context.h"
#include "sixdof/input/schema.h"
#include "sixdof/optimization/optimization_spec.h"

namespace sixdof {

/// The registry of the optimization file. Its [base] subtree is not read by the generic
/// reader: it keeps the table for LoadOptimization, which reads it with the problem schema
/// (ReadProblemTree), --set applied.
const Schema& OptimizationSchema();

/// The node of an inline [base] kept by the [base] subtree while reading (null if none).
const InputNode* InlineBaseNode(ReadScope& scope);

/// optimization.resolved.toml: the optimization as it runs, every key with its value after
/// defaults, --set and --algorithm (each variable's initial value and scale, each metric's
/// smoothing written out), and the base problem inline as [base.*] (its tables inline too),
/// so the file is self-contained. ParseOptimization of the text gives the same spec
/// (DifferingPaths with OptimizationSchema() is empty), except source_file, base_source and
/// the line members, which name where things were read.
std::string FormatResolvedOptimization(const OptimizationSpec& spec);

}  // namespace sixdof
