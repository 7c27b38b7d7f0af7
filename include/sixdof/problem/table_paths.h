#pragma once
// The tabulated functions of a problem file and their scalar paths:
//   [aero.<coefficient>]            coefficients of the report's model (aero.model = "nol"),
//                                   axes (mach, total_aoa_deg[, aero_roll_deg])
//   [atmosphere.density_deviation]  D(h), axis altitude_m
// Scalar paths usable with --set, the optimizer and the fit: "<table>.scale" (a factor on the
// whole table), "<table>.constant" (a coefficient given as a constant) and
// "<table>.values[k]" (one tabulated value, k the 0-based index into `values`, row-major with
// the last axis fastest; aerodynamic tables only).

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sixdof/problem/problem_spec.h"

namespace sixdof {

/// "aero.cx", "atmosphere.density_deviation", ...: every table section a problem may have.
const std::vector<std::string>& TableSections();

/// The axis names a table section accepts, in argument order (a table uses a prefix of them).
std::vector<std::string> TableAxisNames(std::string_view section);

/// The TableSpec of a section, or nullptr if the problem has none.
const TableSpec* FindTable(const ProblemSpec& spec, std::string_view section);
/// The TableSpec of a section, created empty if absent.
TableSpec& TableFor(ProblemSpec& spec, std::string_view section);
/// The same for an [[upper_stage]] (its aero.* sections only).
const TableSpec* FindTable(const UpperStageSpec& stage, std::string_view section);
TableSpec& TableFor(UpperStageSpec& stage, std::string_view section);

/// Whether `path` is "<table section>.scale", "<table section>.constant" or
/// "<table section>.values[k]" (k a non-negative integer; range checked on use).
bool IsTableScalarPath(std::string_view path);
/// For "<section>.values[k]": the section and k; std::nullopt for any other path.
std::optional<std::pair<std::string, std::size_t>> ParseTableValuePath(std::string_view path);
/// "<section>.values[k]".
std::string TableValuePath(std::string_view section, std::size_t k);
/// Value of a table scalar path (nullopt for a constant that is not set or a missing table)
/// of a ProblemSpec or an UpperStageSpec (the path relative to it: "aero.cx.scale").
template <class Owner>
std::optional<double> GetTableScalar(const Owner& spec, std::string_view path);
/// Sets a table scalar; "<t>.scale" and "<t>.values[k]" require the table to exist and k to
/// be in range (InputError otherwise).
template <class Owner>
void SetTableScalar(Owner& spec, std::string_view path, double value);

}  // namespace sixdof
