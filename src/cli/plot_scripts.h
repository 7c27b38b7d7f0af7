#pragma once
// The gnuplot scripts of `sixdof plot`: each writes one figure as PNG (pngcairo) and SVG.
//
//   total_aoa   alpha_bar(t), the quasi-steady trim |K3/delta| delta of linear theory, the
//               band visits shaded, the sigma = 1 crossings marked with kappa, and per event
//               the simulated peak against the predicted R(kappa)/(2 zeta_e) and 1/(2 zeta_e)
//   resonance   top: |p|, p_r and p_ss against time; bottom: sigma(t) with the band
//   rosette     fixed-plane alpha against beta (non-rolling), coloured by time, events marked

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sixdof/analysis/resonance_crossings.h"

namespace sixdof::cli {

/// 1-based column numbers of trajectory.csv that the plots read.
struct TrajectoryColumns {
  int time = 0, total_aoa = 0, aoa = 0, sideslip = 0;
};

struct PlotInput {
  std::string title;                 ///< run name, shown in every title
  std::filesystem::path trajectory;  ///< trajectory.csv
  TrajectoryColumns columns;
  /// resonance.csv with its rows and events; absent: no marks, no resonance diagram, and the
  /// rosette in the integration-frame angles of trajectory.csv.
  std::optional<std::filesystem::path> resonance;
  std::vector<ResonanceRow> rows;
  std::vector<ResonanceEvent> events;
  ResonanceBand band;
};

/// One gnuplot script. Its text holds no name, path or other text from an input file: those
/// are its arguments, run as `gnuplot -c <name>.gp args...` (gnuplot's ARG1, ARG2, ...: string
/// variables, never parsed as commands). Every path argument is absolute, so that none can
/// start with gnuplot's pipe prefixes "<" or "|".
struct PlotScript {
  std::string name;  ///< file stem: <name>.gp, <name>.png, <name>.svg
  std::string text;
  std::vector<std::string> args;
};

/// The column names of a CSV file's header line (trailing blanks and CR dropped); InputError
/// naming the file, with `expected` (what the file should be), when it has no header.
std::vector<std::string> ReadCsvHeader(const std::filesystem::path& file, const std::string& expected);

/// The scripts for the available data, writing into `out_dir` (absolute). Arguments: ARG1 the
/// trajectory.csv, ARG2 the resonance.csv ("" without), ARG3 the output stem, ARG4 the title.
std::vector<PlotScript> MakePlotScripts(const PlotInput& input, const std::filesystem::path& out_dir);

}  // namespace sixdof::cli
