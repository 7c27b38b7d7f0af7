#include "cli/plot_fit.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "cli/gnuplot_runner.h"
#include "sixdof/core/error.h"
#include "sixdof/input/csv_columns.h"
#include "sixdof/simulation/output_row.h"

namespace sixdof::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMeasured = "#b2182b";
constexpr const char* kFitted = "#08519c";
constexpr const char* kGrey = "#737373";

/// A flight name as sixdof fit writes it (it names a folder and a figure).
bool IsFlightName(const std::string& name) {
  return !name.empty() && name != "." && name != ".." &&
         std::all_of(name.begin(), name.end(), [](char c) {
           return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
         });
}

bool IsOutputColumn(const std::string& name) {
  const auto& names = OutputColumnNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}


std::vector<std::string> SplitHeader(const fs::path& file) {
  return ReadCsvHeader(file, "a CSV file written by sixdof fit");
}

/// Flights and their observed columns, in the order of residuals.csv.
std::vector<std::pair<std::string, std::vector<std::string>>> ReadLayout(const fs::path& residuals) {
  const std::vector<std::string> header = SplitHeader(residuals);
  if (header.size() < 8 || header[0] != "flight" || header[1] != "column") {
    throw InputError(InputIssue{residuals.string(), "", 1, "", "the header of residuals.csv (sixdof fit)"});
  }
  std::ifstream in(residuals);
  std::string line;
  std::getline(in, line);
  std::vector<std::pair<std::string, std::vector<std::string>>> layout;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = SplitCsvLine(line);
    if (cells.size() < 3) continue;
    const std::string& flight = cells[0];
    const std::string& column = cells[1];
    if (!IsFlightName(flight) || !IsOutputColumn(column)) {
      throw InputError(InputIssue{residuals.string(), "", static_cast<int>(layout.size()) + 2,
                                  flight + "," + column,
                                  "a flight name of letters, digits, '_', '-', '.' and a "
                                  "trajectory.csv column (residuals.csv of sixdof fit)"});
    }
    if (layout.empty() || layout.back().first != flight) layout.push_back({flight, {}});
    auto& columns = layout.back().second;
    if (columns.empty() || columns.back() != column) columns.push_back(column);
  }
  return layout;
}

/// Output to the stem ARG3.
std::string Terminal(const std::string& format, int height) {
  std::ostringstream s;
  if (format == "png") {
    s << "set terminal pngcairo size 1000," << height << " enhanced font \"DejaVu Sans,11\" linewidth 1.2\n";
  } else {
    s << "set terminal svg size 1000," << height
      << " enhanced font \"DejaVu Sans,11\" linewidth 1.2 background \"white\"\n";
  }
  return s.str() + "set output ARG3.\"." + format + "\"\n";
}

/// Rows of residuals.csv of the flight (ARG4) and the panel's column (word `panel` of ARG5): a
/// gnuplot filter on columns 1 and 2.
std::string Select(int panel, const std::string& value) {
  return "(strcol(1) eq ARG4 && strcol(2) eq word(ARG5, " + std::to_string(panel) + ") ? " + value +
         " : NaN)";
}

PlotScript FlightScript(const fs::path& dir, const fs::path& out_dir, const std::string& flight,
                        const std::vector<std::string>& columns, bool residuals) {
  const fs::path trajectory = fs::absolute(dir / "flights" / flight / "trajectory.csv");
  const std::vector<std::string> names = SplitHeader(trajectory);
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < names.size(); ++i) index[names[i]] = static_cast<int>(i) + 1;
  const std::string data = "ARG1";
  const std::string name = "fit_" + flight + (residuals ? "_residuals" : "_observables");
  const int panels = static_cast<int>(columns.size());
  const int height = 140 + 200 * panels;
  std::ostringstream body;
  body << "set datafile separator \",\"\nset grid linecolor rgb \"#d9d9d9\"\n"
       << "set multiplot layout " << panels << ",1 title ARG4.\""
       << (residuals ? ": normalized residuals (model - measured) / sigma"
                     : ": measured (points, +-sigma) and fitted (line)")
       << "\" noenhanced\n";
  for (int p = 0; p < panels; ++p) {
    const std::string& c = columns[static_cast<std::size_t>(p)];
    // A trajectory.csv column (IsOutputColumn): its label is script text of known characters.
    const std::string label = AxisLabel(c);
    body << "set ylabel \"" << (residuals ? label.substr(0, label.find(" (")) : label)  // residuals: no unit
         << "\" noenhanced\n";
    body << (p + 1 == panels ? "set xlabel \"time (s)\"\n" : "unset xlabel\n");
    if (residuals) {
      body << "plot " << data << " skip 1 using 3:" << Select(p + 1, "$8")
           << " with points pointtype 7 pointsize 0.5 linecolor rgb \"" << kMeasured << "\" notitle, "
           << "0 with lines linecolor rgb \"" << kGrey << "\" notitle, "
           << "1 with lines dashtype 2 linecolor rgb \"" << kGrey << "\" notitle, "
           << "-1 with lines dashtype 2 linecolor rgb \"" << kGrey << "\" notitle, "
           << "2 with lines dashtype 3 linecolor rgb \"" << kGrey << "\" notitle, "
           << "-2 with lines dashtype 3 linecolor rgb \"" << kGrey << "\" notitle\n";
    } else {
      body << "plot ";
      if (index.count(c) && index.count("time_s")) {
        body << "ARG2 skip 1 using " << index["time_s"] << ":" << index[c]
             << " with lines linecolor rgb \"" << kFitted << "\" title \"fitted\", ";
      }
      body << data << " skip 1 using 3:" << Select(p + 1, "$4") << ":7 with yerrorbars pointtype 7 "
           << "pointsize 0.4 linecolor rgb \"" << kMeasured << "\" title \"measured\"\n";
    }
  }
  body << "unset multiplot\n";
  std::ostringstream s;
  s << "# sixdof plot: " << name << " (generated). Names and paths are arguments, never part\n"
    << "# of the script: gnuplot -c " << name
    << ".gp RESIDUALS_CSV TRAJECTORY_CSV OUTPUT_STEM FLIGHT \"COLUMN ...\"\n";
  for (const char* format : {"png", "svg"}) {
    s << "reset\n" << Terminal(format, height) << body.str();
  }
  s << "unset output\n";
  std::string column_list;
  for (const std::string& c : columns) column_list += (column_list.empty() ? "" : " ") + c;
  return {name, s.str(),
          {fs::absolute(dir / "residuals.csv").string(), trajectory.string(),
           fs::absolute(out_dir / name).string(), flight, column_list}};
}

}  // namespace

bool IsFitResultDir(const fs::path& dir) {
  return fs::is_regular_file(dir / "fit.json") && fs::is_regular_file(dir / "residuals.csv");
}

std::vector<PlotScript> MakeFitPlotScripts(const fs::path& dir, const fs::path& out_dir) {
  std::vector<PlotScript> scripts;
  for (const auto& [flight, columns] : ReadLayout(dir / "residuals.csv")) {
    scripts.push_back(FlightScript(dir, out_dir, flight, columns, false));
    scripts.push_back(FlightScript(dir, out_dir, flight, columns, true));
  }
  return scripts;
}

int RunFitPlots(const fs::path& dir, const std::string& out_dir, const std::string& gnuplot, bool quiet) {
  const fs::path out = out_dir.empty() ? fs::absolute(dir / "plots") : fs::absolute(out_dir);
  return RunGnuplotScripts(gnuplot, out, MakeFitPlotScripts(dir, out), quiet);
}

}  // namespace sixdof::cli
