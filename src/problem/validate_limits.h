#pragma once
// Private to validate_problem.cc: the checks of what a problem may ask for (README
// "Reliability", "Limits") and of physical ranges that the per-key checks cannot see.

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <string_view>
#include <vector>

#include "sixdof/core/error.h"

#include "sixdof/problem/problem_spec.h"

namespace sixdof::internal {

using FailFunction = std::function<void(std::string_view path, std::string value, std::string expected)>;

/// - integrator.relative_tolerance >= 1e-14: below it DOPRI5's error estimate is the
///   round-off of double and the steps fall to the step guard (a run of hours);
/// - the number of output samples (t_t - t_0) / output.every_s within the input policy's
///   max_samples, before anything is allocated;
/// - the density deviation D of eq 21 above -1 at every breakpoint (rho = rho_A (1 + D) > 0);
/// - the initial altitude within the atmosphere model's range (the model never extrapolates,
///   and its range event only fires on a crossing);
/// - every table within the policy's max_table_points.
/// Ends with CheckPowered and CheckWeather.
void CheckLimits(const ProblemSpec& spec, const FailFunction& fail);

/// A powered problem (validate_powered.cc): motors within the body (when its stations are
/// given); a launcher's elevation, the geodetic initial set and rolling axes it needs, and
/// no initial velocity, attitude or transverse rate of the file's own (the launcher sets them).
void CheckPowered(const ProblemSpec& spec, const FailFunction& fail);

/// Staging (validate_stages.cc): the motors' stage numbers and ignition keys, separation
/// times after the initial time, increasing, and not before the burnout of the dropped
/// stage's motors; each upper stage lighter than the vehicle below. Called by CheckPowered.
void CheckStaging(const ProblemSpec& spec, const FailFunction& fail);

/// Appends the issues of every [[upper_stage]]'s [vehicle] and [aero] (the problem's own
/// checks of those sections, its keys named "upper_stage[k].vehicle.mass_kg", ...).
void AppendUpperStageIssues(const ProblemSpec& spec, std::vector<InputIssue>* issues);

/// The weather input (validate_weather.cc): [atmosphere.sounding] present exactly when
/// atmosphere.model = "sounding", its levels (CheckSoundingLevels, named by key and element),
/// and wind.model = "sounding" only with a sounding that has winds.
void CheckWeather(const ProblemSpec& spec, const FailFunction& fail);

/// The geometric altitude range (m) of a problem's sounding atmosphere: its lowest level to
/// US 1976's top; nullopt when the model is not a sounding or its levels are not valid.
std::optional<std::pair<double, double>> SoundingRangeM(const ProblemSpec& spec);

}  // namespace sixdof::internal
