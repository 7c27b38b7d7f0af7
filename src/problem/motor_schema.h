#pragma once
// Private to problem/: the [[motor]] table of the problem file (problem_spec.h MotorSpec).

#include "sixdof/input/schema.h"

namespace sixdof {

/// The keys of one [[motor]] table; its finish reads thrust_file into time_s/thrust_n,
/// checks the curve and the grains, and defaults the propellant mass to the grains'.
const Schema& MotorSchema();

}  // namespace sixdof
