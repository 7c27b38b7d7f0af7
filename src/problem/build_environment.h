#pragma once
// Private to build_scenario.cc: the atmosphere and wind models of a problem.

#include "sixdof/environment/atmosphere.h"
#include "sixdof/environment/wind.h"
#include "sixdof/problem/problem_spec.h"

namespace sixdof {

/// The atmosphere: the standard or constant model, or the sounding; the density deviation.
AtmosphereModel BuildAtmosphere(const AtmosphereSpec& a);

/// The wind: none, constant, a table (FROMRA), or the sounding's winds (held outside).
WindModel BuildWind(const WindSpec& w, const AtmosphereSpec& a);

}  // namespace sixdof
