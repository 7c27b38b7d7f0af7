#pragma once
// Private to problem/: the data of the problem registry (problem_schema.h).

#include <vector>

#include "sixdof/input/schema.h"

namespace sixdof {

/// Every key of the problem file, sections in ProblemSpec order, keys in member order.
std::vector<SchemaKey> ProblemRegistryKeys();

/// The [vehicle] and [aero] keys of a ProblemSpec or of an [[upper_stage]] (UpperStageSpec):
/// the same keys, under the same section names.
template <class Owner>
std::vector<SchemaKey> VehicleKeys();
template <class Owner>
std::vector<SchemaKey> AeroKeys();

}  // namespace sixdof
