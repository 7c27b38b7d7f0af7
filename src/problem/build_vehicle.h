#pragma once
// Private to problem/: the vehicle part of BuildScenario: mass properties, aerodynamics and
// propulsion of the launch vehicle and of every upper stage (issue #13 item 4), each stage a
// whole Model with the launch vehicle's environment. Scalar paths are the problem's
// ("vehicle.mass_kg", "aero.cx.scale", "motor[2].thrust_scale") and, for upper stage j,
// prefixed "upper_stage[j].".

#include "problem/scalar_source.h"
#include "sixdof/dynamics/vehicle_model.h"
#include "sixdof/problem/problem_spec.h"

namespace sixdof {

/// Sets model->mass, aero, propulsion, and upper_stages with separation_times_s (the
/// environment and body axes already set: the upper stages copy them).
template <typename T>
void BuildVehicle(const ProblemSpec& spec, ScalarSource<T>& get, Model<T>* model);

}  // namespace sixdof
