#pragma once
// Weather input files (issue #14 item 5): soundings for [atmosphere.sounding] and wind
// tables for [wind], read into the problem's inline arrays (SI) and checked. Every error is
// an InputError naming the file (as the user wrote it), the line, the column and the value as
// written, and what was expected.
//
// Sounding, CSV (one level per row; blank and '#' lines skipped; input/csv_columns.h):
//   height      geopotential_height_m (m') or height_m (geometric, converted as US 1976 does)
//   pressure    pressure_pa or pressure_hpa
//   temperature temperature_k or temperature_c
//   humidity    optional, at most one of dewpoint_k, dewpoint_c, relative_humidity_pct (over
//               water); a blank cell: dry air at that level
//   wind        optional, both or neither: wind_speed_mps, wind_direction_deg (meteorological:
//               the direction it blows FROM, clockwise from true north); a level with a blank
//               cell has no wind (the wind is interpolated across it)
//   Other columns are ignored.
//
// Sounding, University of Wyoming TEXT:LIST (weather.uwyo.edu/upperair, the page as saved or
// its text): the first line whose first words are the column titles `PRES HGHT` starts the
// table; the titles are right-aligned in 7-character fields, the next line holds their units
// and the one after it dashes; then one level per line in the same fixed fields, a blank field
// is a missing value. The table ends at a line starting (after blanks) with a letter or '<'
// (`</PRE>`, "Station information ..."). Used: PRES (hPa), HGHT (geopotential m), TEMP (C),
// DWPT (C), RELH (%), DRCT (deg, from), SKNT (knot); the others (MIXR, THTA, ...) are
// ignored. A level without PRES, HGHT or TEMP is skipped (the archive lists mandatory levels
// below the ground that way); the humidity is DWPT when the table has that column, else RELH
// (a blank field: dry at that level); a level without DRCT or SKNT has no wind. One sounding
// per file.
//
// Checks (both formats): numbers where numbers are expected, at most the input policy's
// max_table_points levels (the file itself within max_file_bytes: ReadInputFile), relative
// humidity in [0, 100] %, dew point above 0 K and at most the temperature; then
// CheckSoundingLevels (src/problem/sounding_check.h): >= 2 levels, heights strictly
// increasing, pressures > 0 and falling with height, temperatures > 0 K, wind speeds >= 0,
// directions in [0, 360].
//
// Wind table, CSV: altitude_m (geometric, strictly increasing, >= 2 rows) and either
// speed_mps + from_azimuth_deg or north_mps + east_mps (speeds >= 0); the [wind] table's
// arrays (wind.model = "table").

#include <filesystem>
#include <string>
#include <string_view>

#include "sixdof/problem/problem_spec.h"

namespace sixdof {

/// Reads a sounding file: format "csv", "wyoming" or "" (Wyoming when a line starts with the
/// titles PRES HGHT, else CSV). Returns the arrays of a SoundingSpec (SI, geopotential
/// heights) and its `format` (the one read); file, source and blend_depth_m are left as
/// default-constructed. Issues name the file `display_name`.
SoundingSpec ReadSoundingFile(const std::filesystem::path& file, const std::string& display_name,
                              const std::string& format = "");

/// The same from the file's text.
SoundingSpec ParseSounding(std::string_view text, const std::string& display_name,
                           const std::string& format = "");

/// Reads a wind table CSV into the altitude_m and the speed/from-azimuth or north/east arrays
/// of a WindSpec (the rest default-constructed).
WindSpec ReadWindTableFile(const std::filesystem::path& file, const std::string& display_name);

}  // namespace sixdof
