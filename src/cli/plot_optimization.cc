#include "cli/plot_optimization.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "cli/gnuplot_runner.h"
#include "cli/plot_scripts.h"
#include "cli/result_text.h"
#include "sixdof/core/error.h"
#include "sixdof/input/csv_columns.h"

namespace sixdof::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kInitial = "#b2182b";
constexpr const char* kOptimum = "#08519c";
constexpr const char* kStartColours[] = {"#08519c", "#e08214", "#1b7837", "#b2182b", "#762a83", "#8c510a"};

PlotScript Script(const std::string& name, const std::string& arguments, std::vector<std::string> defaults,
                  const std::string& body, int width, int height, std::vector<std::string> args) {
  return {name, GnuplotScriptText(name, arguments, defaults, "", body, width, height), std::move(args)};
}

/// `optimum` the columns of trajectory.csv (the optimum's flight figures read them too).
PlotScript BeforeAfterScript(const fs::path& dir, const fs::path& out, const std::string& title,
                             const TrajectoryColumns& optimum_columns) {
  const fs::path initial = fs::absolute(dir / "trajectory_initial.csv"), optimum = fs::absolute(dir / "trajectory.csv");
  const TrajectoryColumns initial_columns = ReadTrajectoryColumns(initial);
  const int t0 = initial_columns.time, a0 = initial_columns.total_aoa;
  const int t1 = optimum_columns.time, a1 = optimum_columns.total_aoa;
  std::ostringstream b;
  b << "stats ARG1 skip 1 using " << a0 << " nooutput name \"INITIAL\"\n"
    << "stats ARG2 skip 1 using " << a1 << " nooutput name \"OPTIMUM\"\n"
    << "set title ARG4.\": total angle of attack, initial design and optimum\" noenhanced\n"
    << "set xlabel \"time (s)\"\nset ylabel \"total angle of attack (deg)\"\nset grid\nset yrange [0:*]\n"
    << "set key top right box opaque spacing 1.3\n"
    << "plot ARG1 skip 1 using " << t0 << ":" << a0 << " with lines linewidth 1.5 linecolor rgb \"" << kInitial
    << "\" title sprintf(\"initial design (peak %.3g deg)\", INITIAL_max), \\\n"
    << "  ARG2 skip 1 using " << t1 << ":" << a1 << " with lines linewidth 2 linecolor rgb \"" << kOptimum
    << "\" title sprintf(\"optimum (peak %.3g deg)\", OPTIMUM_max)\n";
  return Script("total_aoa", "TRAJECTORY_INITIAL_CSV TRAJECTORY_CSV OUTPUT_STEM TITLE",
                {RelativeTo(initial, out), RelativeTo(optimum, out), "total_aoa", title}, b.str(), 1280, 760,
                {initial.string(), optimum.string(), (out / "total_aoa").string(), title});
}

/// The data lines of a CSV file (after its header), each as its first field.
std::vector<std::string> FirstFields(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> fields;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) fields.push_back(SplitCsvLine(line).front());
  return fields;
}

PlotScript ConvergenceScript(const fs::path& csv, const fs::path& out, const std::string& title, int starts) {
  std::ostringstream b;
  b << "set title ARG4.\": objective per iteration\" noenhanced\n"
    << "set xlabel \"iteration (NLopt: objective evaluation)\"\nset ylabel \"objective\"\nset grid\n"
    << (starts > 1 ? "set key top right box opaque\n" : "unset key\n") << "plot ";
  for (int s = 0; s < starts; ++s)
    b << (s ? ", \\\n  " : "") << "ARG1 skip 1 using 2:(column(1) == " << s << " ? column(3) : NaN)"
      << " with linespoints linewidth 1.5 pointtype 7 pointsize 0.6 linecolor rgb \"" << kStartColours[s % 6]
      << "\" title \"start " << s << "\"";
  b << "\n";
  return Script("convergence", "OPTIMIZATION_CSV UNUSED OUTPUT_STEM TITLE",
                {RelativeTo(csv, out), "", "convergence", title}, b.str(), 1280, 760,
                {csv.string(), "", (out / "convergence").string(), title});
}

/// The empirical distribution of validation.csv's first metric (column 4) per design: the
/// designs' rows are consecutive, so each is an `every` range of the file (missing values of
/// failed samples are skipped).
PlotScript ValidationScript(const fs::path& csv, const fs::path& out, const std::string& title) {
  const std::vector<std::string> header = ReadCsvHeader(csv, "validation.csv of sixdof optimize");
  if (header.size() < 4 || header[0] != "design")
    throw InputError(InputIssue{csv.string(), "", 1, "", "the header design,sample,status,<metric>,... (sixdof optimize)"});
  const std::vector<std::string> rows = FirstFields(csv);
  std::vector<std::string> args = {csv.string(), AxisLabel(header[3]), (out / "validation").string(), title};
  std::ostringstream b;
  b << "set title ARG4.\": out-of-sample distribution\" noenhanced\n"
    << "set xlabel ARG2.\" over the validation samples\" noenhanced\n"
    << "set ylabel \"fraction of flights ≤ value\"\nset yrange [0:1.02]\nset grid\n"
    << "set key bottom right box opaque spacing 1.3\nplot ";
  for (std::size_t first = 0, k = 0; first < rows.size(); ++k) {
    std::size_t last = first;
    while (last + 1 < rows.size() && rows[last + 1] == rows[first]) ++last;
    if (k == 5)  // gnuplot -c takes nine arguments: ARG5 ... ARG9
      throw InputError(InputIssue{csv.string(), "", static_cast<int>(first) + 2, rows[first],
                                  "at most five designs, each in consecutive rows (sixdof optimize writes two)"});
    args.push_back(rows[first]);  // ARG5...: the design names, titles of their curves
    b << (k ? ", \\\n  " : "") << "ARG1 skip 1 every ::" << first << "::" << last
      << " using 4:(1.0) smooth cnormal with steps linewidth 2 linecolor rgb \"" << kStartColours[k % 6]
      << "\" title ARGV[" << 5 + k << "].\" design\" noenhanced";
    first = last + 1;
  }
  b << "\n";
  return Script("validation", "VALIDATION_CSV METRIC OUTPUT_STEM TITLE DESIGN...", {}, b.str(), 1280, 760,
                std::move(args));
}

}  // namespace

bool IsOptimizationResultDir(const fs::path& dir) {
  return fs::is_regular_file(dir / "optimization.json") && fs::is_regular_file(dir / "optimization.csv") &&
         fs::is_regular_file(dir / "trajectory_initial.csv");
}

int RunOptimizationPlots(const fs::path& dir, const fs::path& out_dir, const std::string& gnuplot, bool quiet) {
  const fs::path out = out_dir.empty() ? fs::absolute(dir / "plots") : fs::absolute(out_dir);
  const std::string title = ResultName(dir, "optimization.json", "optimization");
  PlotInput optimum;
  optimum.title = title + ", optimum";
  optimum.trajectory = fs::absolute(dir / "trajectory.csv");
  optimum.columns = ReadTrajectoryColumns(optimum.trajectory);
  std::vector<PlotScript> scripts = {BeforeAfterScript(dir, out, title, optimum.columns)};
  const fs::path history = fs::absolute(dir / "optimization.csv");
  const std::vector<std::string> rows = FirstFields(history);
  int starts = 0;  // at most one per row (a start is numbered from 0 and has rows)
  for (const std::string& start : rows) starts = std::max(starts, std::atoi(start.c_str()) + 1);
  starts = std::min<int>(starts, static_cast<int>(std::min<std::size_t>(rows.size(), 64)));
  if (starts > 0) scripts.push_back(ConvergenceScript(history, out, title, starts));
  if (fs::is_regular_file(dir / "validation.csv"))
    scripts.push_back(ValidationScript(fs::absolute(dir / "validation.csv"), out, title));
  for (PlotScript& s : MakeFlightPlotScripts(optimum, out)) scripts.push_back(std::move(s));
  return RunGnuplotScripts(gnuplot, out, scripts, quiet);
}

}  // namespace sixdof::cli
