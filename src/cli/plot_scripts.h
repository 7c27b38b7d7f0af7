#pragma once
// The gnuplot scripts of `sixdof plot`: each writes one figure as PNG (pngcairo) and SVG.
//
//   total_aoa   alpha_bar(t), the quasi-steady trim |K3/delta| delta of linear theory, the
//               band visits shaded, the sigma = 1 crossings marked with kappa, and per event
//               the simulated peak against the predicted R(kappa)/(2 zeta_e) and 1/(2 zeta_e)
//   resonance   top: |p|, p_r and p_ss against time; bottom: sigma(t) with the band
//   rosette     fixed-plane alpha against beta (non-rolling), coloured by time, events marked
//   trajectory  altitude against downrange, coloured by time (plot_flight_scripts.cc)
//   speed       Mach number and airspeed against time
//   spin        spin rate |p| against time, with the resonant spin p_r and
//               the roll drive's steady spin when resonance.csv is there
// Each figure needs its columns: one whose columns `--columns` left out is not drawn.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sixdof/analysis/resonance_crossings.h"

namespace sixdof::cli {

// Colours of the run figures (the fit's and Monte Carlo's have their own): blue the
// simulation, red resonance / theory, orange and grey further curves, sand the resonance band;
// time along the flight from dark blue at launch to dark red at the end.
namespace run_figure {
inline constexpr const char* kBlue = "#08519c";
inline constexpr const char* kRed = "#b2182b";
inline constexpr const char* kOrange = "#e08214";
inline constexpr const char* kGrey = "#4d4d4d";
inline constexpr const char* kBand = "#fde0b6";
inline constexpr const char* kTimePalette =
    "set palette defined (0 \"#1a237e\", 0.3 \"#0288d1\", 0.5 \"#2e7d32\", 0.7 \"#f9a825\", "
    "0.85 \"#e65100\", 1 \"#b71c1c\")\nset cblabel \"time (s)\"\n";
}  // namespace run_figure

/// 1-based column numbers of trajectory.csv that the plots read.
struct TrajectoryColumns {
  int time = 0, total_aoa = 0, aoa = 0, sideslip = 0;
  int altitude = 0, downrange = 0, mach = 0, airspeed = 0, spin = 0;  ///< 0: not in the file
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

/// The text of a script `name` that draws its figure as PNG and as SVG: a header naming its
/// `arguments`, `prelude` once (data blocks), then per format a reset, the terminal (output
/// stem ARG3), the CSV separator and `body`. `defaults` are the arguments' values when gnuplot
/// runs the script without them (paths relative to the figure folder, so that a moved result
/// folder still redraws); a default not made of letters, digits and "._-/" is left out (it
/// would be script text).
std::string GnuplotScriptText(const std::string& name, const std::string& arguments,
                              const std::vector<std::string>& defaults, const std::string& prelude,
                              const std::string& body, int width, int height);

/// A script of a run folder: arguments ARG1 the trajectory.csv, ARG2 the resonance.csv ("" without),
/// ARG3 the output stem, ARG4 the title; their defaults relative to `out`.
PlotScript RunFolderScript(const PlotInput& in, const std::filesystem::path& out, const std::string& name,
                           const std::string& prelude, const std::string& body, int width, int height);

/// A column or metric name as an axis label: words, and its unit suffix in parentheses
/// ("peak_total_aoa_deg" -> "peak total aoa (deg)", "velocity_down_mps" -> "velocity down (m/s)").
std::string AxisLabel(std::string name);

/// `file` relative to the folder `out` (generic separators), "" without a file.
std::string RelativeTo(const std::optional<std::filesystem::path>& file, const std::filesystem::path& out);

/// The figures of a flight's trajectory.csv alone (trajectory, speed, spin), for the columns
/// it has; `in.resonance` adds p_r and p_ss to the spin figure.
std::vector<PlotScript> MakeFlightPlotScripts(const PlotInput& in, const std::filesystem::path& out_dir);

/// The column names of a CSV file's first line (SplitCsvLine of csv_columns.h); InputError
/// naming the file, with `expected` (what the file should be), when it has no header.
std::vector<std::string> ReadCsvHeader(const std::filesystem::path& file, const std::string& expected);

/// The 1-based columns of a trajectory.csv that the plots use, from its header line: InputError
/// naming the file when time_s, total_aoa_deg, aoa_deg or sideslip_deg is missing; the flight
/// figures' columns are 0 when absent.
TrajectoryColumns ReadTrajectoryColumns(const std::filesystem::path& path);

/// The scripts for the available data, writing into `out_dir` (absolute). Arguments: ARG1 the
/// trajectory.csv, ARG2 the resonance.csv ("" without), ARG3 the output stem, ARG4 the title.
std::vector<PlotScript> MakePlotScripts(const PlotInput& input, const std::filesystem::path& out_dir);

}  // namespace sixdof::cli
