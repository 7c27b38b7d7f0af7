#pragma once
// Thrust curve files (issue #13): RASP .eng files and two-column CSV, read into the
// vehicle/motor.h ThrustCurve and checked.
//
// The curve is kept exactly as written: linear between its points, zero before the first
// and after the last. RocketPy prepends a (0, 0) point when a curve's first time is after 0
// (a ramp from ignition); this reader does not: write the (0, 0) point in the file to fly
// RocketPy's curve (the reference thrust.csv files carry it).
//
//   .eng  RASP: ';' starts a comment (whole lines or after the numbers), blank lines are
//         ignored; the first other line is the header
//           name diameter_mm length_mm delays propellant_kg total_kg manufacturer
//         then one point per line: time (s) and thrust (N).
//   .csv  the header `time_s,thrust_n` (exactly these columns, in this order), then one
//         point per row; blank lines and lines starting with '#' are ignored.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sixdof/vehicle/motor.h"

namespace sixdof {

/// Most points a thrust curve file may hold.
inline constexpr std::size_t kMaxThrustCurvePoints = 100000;

/// The header line of a RASP .eng file.
struct EngHeader {
  std::string name;
  double diameter_mm = 0.0;
  double length_mm = 0.0;
  std::string delays;  ///< e.g. "P" (plugged) or "6-10-14"
  double propellant_kg = 0.0;
  double total_kg = 0.0;  ///< loaded motor mass
  std::string manufacturer;
  int line = 0;  ///< 1-based line of the header in the file
};

/// A thrust curve file's content: the curve, each point's 1-based line, and the header of
/// an .eng file (absent for CSV).
struct ThrustCurveFile {
  ThrustCurve curve;
  std::vector<int> point_lines;
  std::optional<EngHeader> header;
};

/// Reads and checks (CheckThrustCurve) the thrust curve in `file`, by its extension (.eng or
/// .csv, any case), through ReadInputFile(file, "thrust curve file"). Issues name the file as
/// `display_name` (the path as the user wrote it) and the line. Throws InputError.
ThrustCurveFile ReadThrustCurveFileWithHeader(const std::filesystem::path& file,
                                              const std::string& display_name);

/// ReadThrustCurveFileWithHeader(file, display_name).curve.
ThrustCurve ReadThrustCurveFile(const std::filesystem::path& file, const std::string& display_name);

/// Throws InputError unless: as many thrusts as times and at least 2 points (checked first),
/// times finite and strictly increasing, the first >= 0, thrusts finite and >= 0 (every bad
/// point is listed, up to 20 issues), then a positive total impulse. key_path is the table holding the curve (a problem file's motor,
/// whose keys time_s and thrust_n are the curve), empty for a curve file. A point's issue has
/// the key `<key_path>.time_s[i]` or `<key_path>.thrust_n[i]` (i from 1; `time_s[i]`,
/// `thrust_n[i]` when key_path is empty, the CSV columns) and the line point_lines[i] (0 when
/// point_lines is shorter); curve-wide issues (too few points, no impulse) have the key
/// key_path (or "thrust curve") and the first point's line.
void CheckThrustCurve(const ThrustCurve& curve, const std::string& file, const std::string& key_path,
                      const std::vector<int>& point_lines);

/// The same with every issue at the line `first_line_or_0` (where the curve starts, e.g. its
/// key in a problem file; 0 when unknown): the point is named by its index in the key.
void CheckThrustCurve(const ThrustCurve& curve, const std::string& file, const std::string& key_path,
                      int first_line_or_0);

}  // namespace sixdof
