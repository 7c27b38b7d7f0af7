#pragma once
// Private: the U.S. Standard Atmosphere 1976 above 86 km (us1976_upper.cc).

#include "sixdof/environment/air_properties.h"

namespace sixdof::us1976 {

/// Air properties at geometric altitude z (m), 86 km < z <= 1000 km.
template <typename T>
AirProperties<T> CalcUpper(const T& z);

/// Whether this process has built the interpolation grid yet (the first CalcUpper call does;
/// nothing before main does: tests/unit/environment/us1976_lazy_test.cc).
bool UpperTablesBuilt();

}  // namespace sixdof::us1976
