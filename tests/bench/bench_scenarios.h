#pragma once
// Scenarios shared by the benchmarks (README "Performance") and the instruction-count probe
// (rhs_count.cc).

#include "sixdof/simulation/scenario.h"

namespace sixdof::bench {

/// NESC case 9 model and initial state, built in code (WGS-84, J2, US 1976, drag sphere).
template <typename T>
Scenario<T> Case9();

/// A Basic-Finner-sized vehicle with all twelve coefficients tabulated: 8 Mach x 6 alpha_bar
/// (x 7 theta' for C_y, C_z, C_l, C_m, C_n), WGS-84, J2, US 1976.
template <typename T>
Scenario<T> FullTableVehicle(BodyAxes axes, double spin_radps);

/// A state with the Jet's derivative parts seeded (identity on components first..first+3);
/// double: unchanged.
template <typename T>
StateVector<T> Seeded(const StateVector<T>& y, int first);

}  // namespace sixdof::bench
