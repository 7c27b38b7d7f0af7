#pragma once
// Physical and consistency checks of a ProblemSpec, after LoadProblem (which checks syntax,
// names, types and required keys) and after any programmatic change (SetScalar).

#include <string>

#include "sixdof/problem/problem_spec.h"

namespace sixdof {

/// Checks every value for physical sense and consistency; returns if all is well, else throws
/// one InputError listing every issue. Each issue names ProblemSpec::source_file and the line
/// of the key (from source_lines; a key set by --set is reported as "--set key.path" with no
/// file), the key path, the value and what was expected.
///
/// Checks: no NaN or infinity; allowed string values; mass, inertias > 0 and the triangle
/// inequality of the principal inertias; body_axes = "nonrolling" only when I_y == I_z;
/// reference area > 0, reference lengths > 0 when given or used; minimum airspeed > 0;
/// tolerances > 0, step sizes >= 0, min_step_s < max_step_s when max_step_s > 0, rk4
/// step_s > 0, max_steps > 0; termination.time_s > initial.time_s; output sampling
/// (every_s >= 0, every_steps >= 0, not both 0); the wind (constant: exactly one of
/// speed_mps + from_azimuth_deg or north_mps + east_mps, speed >= 0; table: >= 2 strictly
/// increasing altitude breakpoints and exactly one pair of value arrays of that length);
/// the Earth (radius_m, semi_major_axis_m, gm_m3ps2 > 0, 0 <= flattening < 1,
/// surface_gravity_mps2 > 0 when set); the constant atmosphere (density, pressure >= 0,
/// speed of sound, temperature > 0); |latitude| <= 90 deg, altitude > -5000 m;
/// orthogonality_iterations >= 0; the weather input ([atmosphere.sounding] exactly with
/// atmosphere.model = "sounding", its levels by key and element, wind.model = "sounding" only
/// with a sounding that has winds, a start at or above its lowest level).
void ValidateProblem(const ProblemSpec& spec);

/// ValidateProblem for a problem read from a subtree of another file (ReadProblemTree): the
/// issues located in that file name their keys with `key_prefix` ("base."), as written there.
void ValidateProblemTree(const ProblemSpec& spec, const std::string& key_prefix);

}  // namespace sixdof
