#include "cli/plot_montecarlo.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <tuple>

#include "cli/exit_codes.h"
#include "cli/gnuplot_runner.h"
#include "cli/plot_montecarlo_data.h"
#include "cli/result_text.h"
#include "sixdof/core/error.h"
#include "sixdof/core/format_number.h"

namespace sixdof::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char *kBlue = "#08519c", *kBand = "#9ecae1", *kRed = "#d7301f", *kGrey = "#737373",
                     *kPoints = "#969696";
constexpr std::array<const char*, 3> kSigma = {"#08519c", "#2171b5", "#6baed6"};   // k = 1, 2, 3
constexpr std::array<const char*, 3> kLinear = {"#a63603", "#e6550d", "#fd8d3c"};  // linear analysis
constexpr std::array<const char*, 3> kContent = {"39.3 %", "86.5 %", "98.9 %"};  // 1 - exp(-k^2/2)
/// The arguments of every script (gnuplot's ARG1 ... ARG7). DATA_CSV is ellipses.csv or
/// running_mean.csv; each is "" where a figure has none.
constexpr const char* kArguments = "SAMPLES_CSV DATA_CSV OUTPUT_STEM STUDY METRIC INPUT RHO";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Num(double v) { return std::isfinite(v) ? FormatNumber(v) : "NaN"; }

/// A number for a legend or a title: 4 significant digits, whole numbers from 10^4 to 10^9.
std::string Short(double v, const char* format = "%.4g") {
  char text[40];
  std::snprintf(text, sizeof text, std::abs(v) >= 1e4 && std::abs(v) < 1e9 ? "%.0f" : format, v);
  return text;
}

std::string Rgb(const char* colour) { return std::string(" linecolor rgb \"") + colour + "\""; }

struct Files {
  fs::path dir, samples, running_mean, ellipses, out_dir;
  std::string study;       ///< statistics.json's "study", else the folder's name
  std::string confidence;  ///< "95 % " from statistics.json's "confidence", or ""
};

/// A script writing PNG (pngcairo) and SVG to the stem ARG3, with its arguments.
PlotScript Script(const Files& files, const std::string& name, const std::string& body, int width,
                  int height, const fs::path& data = {}, const std::string& metric = "",
                  const std::string& input = "", const std::string& rho = "") {
  std::ostringstream s;
  s << "# sixdof plot: " << name << " (generated). Names and paths are arguments, never part\n"
    << "# of the script: gnuplot -c " << name << ".gp " << kArguments << "\n";
  for (const std::string format : {"png", "svg"})
    s << "reset\nset terminal " << (format == "png" ? "pngcairo" : "svg") << " size " << width << ","
      << height << " enhanced font \"DejaVu Sans,11\" linewidth 1.2"
      << (format == "png" ? "" : " background \"white\"") << "\nset output ARG3.\"." << format << "\"\n"
      << "set datafile separator \",\"\nset grid linecolor rgb \"#d9d9d9\"\n" << body;
  s << "unset output\n";
  return {name, s.str(), {files.samples.string(), data.string(), (files.out_dir / name).string(),
                          files.study, metric, input, rho}};
}

/// Column `column` of the rows of samples.csv where `ok` (a gnuplot condition) holds, else NaN.
std::string Ok(const std::string& ok, int column) {
  return "((" + ok + ") ? column(" + std::to_string(column) + ") : NaN)";
}

/// The largest tic step of the 1-2-5 series not above `raw` (> 0).
double TicStepAtMost(double raw) {
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  return decade * (raw >= 5 * decade ? 5 : raw >= 2 * decade ? 2 : 1);
}

/// The next step of the 1-2-5 series.
double NextTicStep(double step) {
  const double decade = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double m = step / decade;
  return decade * (m < 1.5 ? 2 : m < 3.5 ? 5 : 10);
}

PlotScript ImpactScript(const Files& files, const std::string& ok, int north, int east, long points, Box box) {
  std::ostringstream b, plot;
  plot << "plot ARG1 skip 1 using " << Ok(ok, east) << ":" << north << " with points pointtype 7 "
       << "pointsize 0.45" << Rgb(kPoints) << " title \"ok samples\"";
  // The outlines of ellipses.csv, each source and k in turn, as filters on the file.
  Row h;
  const std::vector<Row> ellipses =
      files.ellipses.empty() ? std::vector<Row>()
                             : ReadTable(files.ellipses, {"source", "k_sigma", "north_m", "east_m"},
                                         "ellipses.csv of sixdof montecarlo", &h);
  const int source = Find(h, "source"), k = Find(h, "k_sigma"), en = Find(h, "north_m"), ee = Find(h, "east_m");
  bool outlines = false;
  for (const bool linear : {false, true}) {
    for (std::size_t sigma = 1; sigma <= 3; ++sigma) {
      bool found = false;
      for (const Row& r : ellipses) {
        if (Text(r, source) != (linear ? "linear" : "montecarlo") || Cell(r, k) != static_cast<double>(sigma) ||
            !std::isfinite(Cell(r, en) + Cell(r, ee)))
          continue;
        found = outlines = true;
        box.Add(Cell(r, en), Cell(r, ee));
      }
      if (!found) continue;
      plot << ", \\\n  ARG2 skip 1 using (strcol(" << source << ") eq \"" << (linear ? "linear" : "montecarlo")
           << "\" && column(" << k << ") == " << sigma << " ? column(" << ee << ") : NaN):" << en
           << " with lines linewidth " << (linear ? "1.8 dashtype 2" : "2")
           << Rgb((linear ? kLinear : kSigma)[sigma - 1]) << " title \"" << (linear ? "linear " : "") << sigma
           << "-sigma (" << kContent[sigma - 1] << ")\"";
    }
  }
  // The mean points and CEP circles of point.csv.
  const fs::path point = files.dir / "point.csv";
  const std::vector<Row> points_csv =
      !fs::is_regular_file(point) ? std::vector<Row>()
                                  : ReadTable(point, {"source", "mean_north_m", "mean_east_m", "cep_m"},
                                              "point.csv of sixdof montecarlo", &h);
  for (const Row& r : points_csv) {
    const bool linear = Text(r, Find(h, "source")) == "linear";
    const double n = Cell(r, Find(h, "mean_north_m")), e = Cell(r, Find(h, "mean_east_m")),
                 cep = Cell(r, Find(h, "cep_m"));
    if ((!linear && Text(r, Find(h, "source")) != "montecarlo") || !std::isfinite(n + e)) continue;
    if (cep > 0 && std::isfinite(cep)) {
      box.Add(n, e, cep);
      plot << ", \\\n  " << Num(e) << " + " << Num(cep) << "*cos(t), " << Num(n) << " + " << Num(cep)
           << "*sin(t) with lines linewidth 1.8 " << (linear ? "dashtype 2" : "") << Rgb(kRed) << " title \""
           << (linear ? "linear " : "") << "CEP " << Short(cep) << " m (50 %)\"";
    }
    b << (linear ? "$linear" : "$montecarlo") << " << EOD\n" << Num(e) << "," << Num(n) << "\nEOD\n";
    plot << ", \\\n  " << (linear ? "$linear" : "$montecarlo") << " using 1:2 with points pointtype "
         << (linear ? "6" : "2") << " pointsize 2 linewidth 2" << Rgb(linear ? kLinear[0] : "black")
         << " title \"" << (linear ? "linear " : "") << "mean point\"";
  }
  // Equal scales: the canvas takes the box's aspect, plus the margins and the key on the right.
  // Tics: on the shorter axis a 1-2-5 step that gives it at least 3 (~80 pixels apart); the
  // longer axis the same step (square grid cells) unless its labels would come closer than 60
  // pixels, then the next larger 1-2-5 steps.
  const double aspect = std::clamp((box.e1 - box.e0) / std::max(box.n1 - box.n0, 1e-9), 0.05, 20.0);
  const double width = std::min(660 * aspect, 1300.0), height = width / aspect;
  const double short_m = std::min(box.e1 - box.e0, box.n1 - box.n0);
  const double long_m = std::max(box.e1 - box.e0, box.n1 - box.n0);
  const double short_step = TicStepAtMost(short_m / std::max(3.0, std::min(width, height) / 80));
  double long_step = short_step;
  while (long_step > 0 && long_m / long_step > std::max(width, height) / 60) long_step = NextTicStep(long_step);
  const bool east_short = box.e1 - box.e0 < box.n1 - box.n0;
  if (short_step > 0 && std::isfinite(short_step) && std::isfinite(long_step))
    b << "set xtics " << Num(east_short ? short_step : long_step) << "\nset ytics "
      << Num(east_short ? long_step : short_step) << "\n";
  b << "set title ARG4.\": impact dispersion (" << points << " ok samples)\" noenhanced\n"
    << "set xlabel \"east (m)\"\nset ylabel \"north (m)\"\nset size ratio -1\nset parametric\n"
    << "set key outside right top box spacing 1.2\nset trange [0:2*pi]\nset samples 200\n"
    << "set autoscale noextend\nset offsets graph 0.03, graph 0.03, graph 0.03, graph 0.03\n";
  return Script(files, "impact_dispersion", b.str() + plot.str() + "\n",
                static_cast<int>(std::max(width + 440, 700.0)), static_cast<int>(std::max(height + 130, 420.0)),
                outlines ? files.ellipses : fs::path());
}

/// A vertical line at x = value, for the whole height.
std::string VerticalLine(int tag, double value, const char* colour, const char* style) {
  return "set arrow " + std::to_string(tag) + " from " + Num(value) + ", graph 0 to " + Num(value) +
         ", graph 1 nohead" + Rgb(colour) + " " + style + " front\n";
}

PlotScript HistogramScript(const Files& files, const std::string& ok, const Metric& m) {
  const auto& s = m.stats;  // n, mean, std, p1, p5, p50, p95, p99
  const long bins = std::clamp(std::lround(std::sqrt(static_cast<double>(m.ok))), 8L, 60L);
  // Bins over [min, max], or over p1 ... p99 widened by a quarter when outliers would squeeze
  // the body of the distribution into a few bins (those beyond fall into the end bins).
  const double core = s[7] - s[3];
  const bool clip = core > 0 && m.max - m.min > 4 * core;
  const double lo = clip ? std::max(m.min, s[3] - 0.25 * core) : m.min;
  const double hi = clip ? std::min(m.max, s[7] + 0.25 * core) : m.max;
  const double span = hi - lo;
  const double width = span > 0 ? span / static_cast<double>(bins) : std::max(std::abs(m.max), 1.0) * 1e-3;
  const double low = span > 0 ? lo : lo - width / 2, high = span > 0 ? hi : lo + width / 2;
  double x0 = low, x1 = high;
  std::ostringstream b, keys;
  b << "set title ARG4.\": \".ARG5.\" (" << m.ok << (m.ok == 1 ? " ok sample" : " ok samples")
    << ")\" noenhanced\nset xlabel ARG5 noenhanced\nset ylabel \"samples\"\nset yrange [0:*]\n"
    << "set offsets 0, 0, graph 0.08, 0\nset key outside right top box spacing 1.2\n"
    << "set style fill solid 0.55 border" << Rgb(kBlue) << "\nset boxwidth " << Num(width) << " absolute\n"
    << "slot(x) = floor((x - " << Num(low) << ")/" << Num(width) << ")\nbin(x) = " << Num(low) << " + "
    << Num(width) << "*((slot(x) < 0 ? 0 : slot(x) < " << bins << " ? slot(x) : " << bins - 1
    << ") + 0.5)\n";
  int tag = 1;
  using Line = std::tuple<std::size_t, const char*, const char*>;  // percentile, colour, style
  for (const auto& [i, colour, style] :
       {Line{3, kPoints, "dashtype 3 linewidth 1.5"}, Line{7, kPoints, "dashtype 3 linewidth 1.5"},
        Line{4, kGrey, "dashtype 2 linewidth 1.5"}, Line{6, kGrey, "dashtype 2 linewidth 1.5"},
        Line{5, "black", "linewidth 2"}})
    if (s[i] >= low - width && s[i] <= high + width) b << VerticalLine(tag++, s[i], colour, style);
  keys << ", \\\n  keyentry with lines linewidth 2" << Rgb("black") << " title \"median " << Short(s[5])
       << "\", \\\n  keyentry with lines dashtype 2 linewidth 1.5" << Rgb(kGrey) << " title \"p5 "
       << Short(s[4]) << ", p95 " << Short(s[6]) << "\", \\\n  keyentry with lines dashtype 3 linewidth 1.5"
       << Rgb(kPoints) << " title \"p1 " << Short(s[3]) << ", p99 " << Short(s[7]) << "\"";
  if (clip) {
    keys << ", \\\n  keyentry with boxes" << Rgb(kBand) << " title \"min " << Short(m.min) << ", max "
         << Short(m.max) << ": in the end bins\"";
  }
  for (const auto& [limit, word] : {std::pair{m.above, "above"}, std::pair{m.below, "below"}}) {
    const double range = std::max(high - low, width);  // a limit far off is in the key alone
    const bool near = limit && *limit >= low - 2 * range && *limit <= high + 2 * range;
    if (near) b << VerticalLine(tag++, *limit, kRed, "linewidth 2.5");
    if (near) x0 = std::min(x0, *limit - 0.02 * range), x1 = std::max(x1, *limit + 0.02 * range);
    if (limit)
      keys << ", \\\n  keyentry with lines linewidth 2.5" << Rgb(kRed) << " title \"limit: " << word << " "
           << Short(*limit) << (near ? "" : (*limit > high ? " (off scale →)" : " (off scale ←)")) << "\"";
  }
  // Rows not counted go to the first bin with weight 0: NaN would split the data, and smooth
  // frequency sums each part apart.
  const std::string c = std::to_string(m.column);
  b << "set xrange [" << Num(x0 - width / 2) << ":" << Num(x1 + width / 2) << "]\nok = 0\n"
    << "plot ARG1 skip 1 using (ok = " << ok << " && column(" << c << ") == column(" << c
    << "), ok ? bin(column(" << c << ")) : bin(" << Num(low) << ")):(ok ? 1 : 0) smooth frequency with boxes"
    << Rgb(kBand) << " title \"ok samples\"";
  if (std::isfinite(s[1]) && s[2] > 0 && std::isfinite(s[2]))
    b << ", \\\n  " << m.ok << "*" << Num(width) << "*exp(-0.5*((x - " << Num(s[1]) << ")/" << Num(s[2])
      << ")**2)/(" << Num(s[2]) << "*sqrt(2*pi)) with lines linewidth 1.5" << Rgb(kBlue)
      << " title \"normal, mean " << Short(s[1]) << ", σ " << Short(s[2]) << "\"";
  return Script(files, "histogram_" + std::to_string(m.index), b.str() + keys.str() + "\n", 1200, 640, {},
                AxisLabel(m.name));
}

PlotScript RunningMeanScript(const Files& files, const Row& header, const Metric& m) {
  std::vector<InputIssue> issues;
  const auto find = [&](const std::string& name) {
    if (!Find(header, name))
      issues.push_back({files.running_mean.string(), name, 1, "",
                        "a column of that name in the header (running_mean.csv of sixdof montecarlo)"});
    return Find(header, name);
  };
  const int x = find("samples"), mean = find(m.name + "_mean"), low = find(m.name + "_ci_low"),
            high = find(m.name + "_ci_high");
  if (!issues.empty()) throw InputError(issues);
  // The band of the first few samples is wide: at most one standard deviation about the mean.
  const double sd = m.stats[2] > 0 && std::isfinite(m.stats[1]) ? m.stats[2] : kNaN;
  const double lo = std::isfinite(sd) ? m.stats[1] - sd : m.min - 1e-6 * std::max(std::abs(m.min), 1.0),
               hi = std::isfinite(sd) ? m.stats[1] + sd : m.max + 1e-6 * std::max(std::abs(m.max), 1.0);
  std::ostringstream b;
  b << "set title ARG4.\": running mean of \".ARG5.\" over the ok samples\" noenhanced\n"
    << "set xlabel \"samples\"\nset ylabel ARG5 noenhanced\nset key bottom right box opaque spacing 1.2\n"
    << "set yrange [" << Num(lo) << " < * : * < " << Num(hi) << "]\n"
    << "plot ARG2 skip 1 using " << x << ":" << low << ":" << high << " with filledcurves fillcolor rgb \""
    << kBand << "\" fillstyle solid 0.6 noborder title \"" << files.confidence << "confidence band of the "
    << "mean\", \\\n  ARG2 skip 1 using " << x << ":" << mean << " with lines linewidth 2" << Rgb(kBlue)
    << " title \"running mean\"";
  if (std::isfinite(m.stats[1]))
    b << ", \\\n  " << Num(m.stats[1]) << " with lines dashtype 2" << Rgb(kGrey) << " title \"final mean "
      << Short(m.stats[1]) << "\"";
  return Script(files, "running_mean_" + std::to_string(m.index), b.str() + "\n", 1000, 560,
                files.running_mean, AxisLabel(m.name));
}

PlotScript InfluenceScript(const Files& files, const std::string& ok, const Metric& m) {
  std::ostringstream b;
  b << "set title ARG4.\": \".ARG5.\" against its most influential input (Spearman ρ = \".ARG7.\")\" "
    << "noenhanced\nset xlabel ARG6 noenhanced\nset ylabel ARG5 noenhanced\nunset key\n"
    << "plot ARG1 skip 1 using " << Ok(ok, m.input_column) << ":" << m.column << " with points "
    << "pointtype 7 pointsize 0.55" << Rgb(kBlue) << "\n";
  return Script(files, "influence_" + std::to_string(m.index), b.str(), 1000, 680, {}, AxisLabel(m.name), AxisLabel(m.input),
                std::isfinite(m.rho) ? Short(m.rho, "%.3f") : "undefined");
}

}  // namespace

bool IsMonteCarloResultDir(const fs::path& dir) {
  return fs::is_regular_file(dir / "samples.csv") && fs::is_regular_file(dir / "statistics.json");
}

std::vector<PlotScript> MakeMonteCarloPlotScripts(const fs::path& dir, const fs::path& out_dir) {
  const fs::path abs = fs::absolute(dir).lexically_normal();
  Files files{abs, abs / "samples.csv", abs / "running_mean.csv",
              fs::is_regular_file(abs / "ellipses.csv") ? abs / "ellipses.csv" : fs::path(),
              fs::absolute(out_dir), "", ""};
  const JsonMembers json = ReadJsonMembers(abs / "statistics.json", "statistics.json written by sixdof montecarlo");
  const auto study = json.strings.find("study");
  files.study = study != json.strings.end() && !study->second.empty() ? study->second : FolderName(abs);
  if (const auto level = json.numbers.find("confidence");
      level != json.numbers.end() && level->second > 0 && level->second < 1)
    files.confidence = Short(100 * level->second) + " % ";
  const Row header = ReadCsvHeader(files.samples, "samples.csv written by sixdof montecarlo");
  const int status = Find(header, "status");
  if (header.empty() || header[0] != "sample" || status == 0)
    throw InputError(InputIssue{files.samples.string(), "", 1, Join(header),
                                "the header sample,<inputs...>,status,<metrics...>,steps,message "
                                "(samples.csv of sixdof montecarlo)"});
  std::vector<Metric> metrics = ReadSummary(abs / "summary.csv", header);
  const Row running = ReadCsvHeader(files.running_mean, "running_mean.csv written by sixdof montecarlo");
  const int north = Find(header, "impact_north_m"), east = Find(header, "impact_east_m");
  Box box;
  const long points = ScanSamples(files.samples, status, north, east, &metrics, &box);
  std::vector<PlotScript> scripts;
  // An ok sample's row; the numeric steps column first, since a line break in a (quoted) message
  // makes short lines, on which strcol(status) would fail.
  const int steps = Find(header, "steps");
  const std::string ok = (steps > 0 ? "valid(" + std::to_string(steps) + ") && " : std::string()) + "strcol(" +
                         std::to_string(status) + ") eq \"ok\"";
  if (points > 0) scripts.push_back(ImpactScript(files, ok, north, east, points, box));
  for (const Metric& m : metrics) {
    if (m.ok == 0) continue;  // nothing to draw
    scripts.push_back(HistogramScript(files, ok, m));
    scripts.push_back(RunningMeanScript(files, running, m));
    if (m.input_column > 0) scripts.push_back(InfluenceScript(files, ok, m));
  }
  return scripts;
}

int RunMonteCarloPlots(const fs::path& dir, const std::string& out_dir, const std::string& gnuplot,
                       bool quiet) {
  const fs::path out = out_dir.empty() ? fs::absolute(dir / "plots") : fs::absolute(out_dir);
  const std::vector<PlotScript> scripts = MakeMonteCarloPlotScripts(dir, out);
  if (scripts.empty() && !quiet)
    std::cout << "sixdof plot: no ok sample in " << dir.string() << ": no figures\n";
  return scripts.empty() ? kExitOk : RunGnuplotScripts(gnuplot, out, scripts, quiet);
}

int WriteMonteCarloPlots(const fs::path& dir, bool quiet) {
  // montecarlo prints the plots folder itself
  return DrawPlotsAfter("montecarlo", [&] { return RunMonteCarloPlots(dir, "", "gnuplot", /*quiet=*/true); }, quiet);
}

}  // namespace sixdof::cli
