#pragma once
// The base problem of a study file (optimize.toml, montecarlo.toml): `<section>.problem`, a
// problem file relative to the study file, or an inline [base] table whose sub-tables are the
// problem's sections; and the check of a study's scalar path against it.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sixdof/input/document.h"
#include "sixdof/input/read_context.h"
#include "sixdof/problem/problem_spec.h"

namespace sixdof {

/// Reads the base problem: the file named by `<section>.problem` or the inline [base] node
/// (not both), with the --set `overrides` applied and validated; every issue goes to the
/// scope's context. *base_source becomes the file's path or "<file> [base]". False when
/// there is no valid base.
bool LoadStudyBase(std::string_view section, const InputNode* inline_base,
                   const std::vector<std::string>& overrides, std::string* base_source,
                   ProblemSpec* base, ReadScope& scope);

/// The base problem's value at a study's path (0 for an optional key that is not set); an
/// issue at `key` of the item (with the nearest path) when it is not a numeric scalar path.
std::optional<double> BasePathValue(const ProblemSpec& base, const std::string& path,
                                    ReadScope& item, std::string_view key = "path");

}  // namespace sixdof
