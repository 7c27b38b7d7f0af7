#pragma once
// Private to problem/: the data of the problem registry (problem_schema.h).

#include <vector>

#include "sixdof/input/schema.h"

namespace sixdof {

/// Every key of the problem file, sections in ProblemSpec order, keys in member order.
std::vector<SchemaKey> ProblemRegistryKeys();

}  // namespace sixdof
