#include "cli/plot_scripts.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "sixdof/core/error.h"
#include "sixdof/core/format_number.h"
#include "sixdof/input/csv_columns.h"

namespace sixdof::cli {
namespace {

using namespace run_figure;


/// The arguments of every script (gnuplot's ARG1 ... ARG4).
constexpr const char* kArguments = "TRAJECTORY_CSV RESONANCE_CSV OUTPUT_STEM TITLE";

std::string Num(double value) { return std::isfinite(value) ? FormatNumber(value) : "NaN"; }

/// 1-based column of a resonance.csv column.
int Col(ResonanceColumn c) { return static_cast<int>(c) + 1; }

bool HasCrossing(const PlotInput& in) {
  for (const ResonanceEvent& e : in.events)
    if (e.kind == ResonanceEventKind::kCrossing) return true;
  return false;
}

/// Shaded band visits and dashed lines at the sigma = 1 crossings (time on x).
std::string EventMarks(const PlotInput& in, bool labels) {
  std::ostringstream s;
  int tag = 1;
  for (const ResonanceEvent& e : in.events) {
    s << "set object " << tag << " rect from " << Num(e.band_entry_time_s) << ", graph 0 to "
      << Num(e.band_exit_time_s) << ", graph 1 behind fillcolor rgb \"" << kBand
      << "\" fillstyle solid 1.0 noborder\n";
    if (e.kind == ResonanceEventKind::kCrossing) {
      s << "set arrow " << tag << " from " << Num(e.time_s) << ", graph 0 to " << Num(e.time_s)
        << ", graph 1 nohead linecolor rgb \"" << kRed << "\" dashtype 2 linewidth 1.5 front\n";
      if (labels) {
        s << "set label " << tag << " \"σ = 1 " << (e.direction > 0 ? "↑" : "↓") << "\\nκ = "
          << std::fixed;
        s.precision(2);
        s << e.kappa << "\" at " << Num(e.time_s) << ", graph 0.96 offset 0.6,0 boxed textcolor rgb \""
          << kRed << "\" front\n";
        s.unsetf(std::ios::floatfield);
        s.precision(6);
      }
    } else if (labels) {
      s << "set label " << tag << " \"near σ = 1\\n(σ_{min |σ-1|} = " << std::fixed;
      s.precision(3);
      s << e.spin_ratio << ")\" at " << Num(e.time_s) << ", graph 0.96 offset 0.6,0 boxed textcolor rgb \""
        << kRed << "\" front\n";
      s.unsetf(std::ios::floatfield);
      s.precision(6);
    }
    ++tag;
  }
  return s.str();
}

/// The row nearest in time (null without rows).
const ResonanceRow* Nearest(const std::vector<ResonanceRow>& rows, double time_s) {
  const ResonanceRow* nearest = nullptr;
  for (const ResonanceRow& r : rows)
    if (nearest == nullptr || std::abs(r[kResTime] - time_s) < std::abs((*nearest)[kResTime] - time_s))
      nearest = &r;
  return nearest;
}

/// $events, one line per event: 1 peak time, 2 event time, 3 simulated peak, 4 passage
/// prediction, 5 steady prediction (deg), 6-7 fixed-plane beta, alpha at the event, 8-9 at the
/// simulated peak (deg). Comma-separated: the scripts read the CSV files with separator ",".
std::string EventsBlock(const PlotInput& in) {
  std::ostringstream s;
  s << "$events << EOD\n";
  for (const ResonanceEvent& e : in.events) {
    const double trim = e.trim_angle_deg;
    const ResonanceRow* at = Nearest(in.rows, e.time_s);
    const ResonanceRow* peak = Nearest(in.rows, e.peak_time_s);
    const auto angle = [](const ResonanceRow* r, ResonanceColumn c) { return r ? (*r)[c] : NAN; };
    s << Num(e.peak_time_s) << "," << Num(e.time_s) << "," << Num(e.peak_total_aoa_deg) << ","
      << Num(e.passage_amplification * trim) << "," << Num(e.steady_amplification * trim) << ","
      << Num(angle(at, kResSideslipFixedPlane)) << "," << Num(angle(at, kResAoaFixedPlane)) << ","
      << Num(angle(peak, kResSideslipFixedPlane)) << "," << Num(angle(peak, kResAoaFixedPlane))
      << "\n";
  }
  s << "EOD\n";
  return s.str();
}

PlotScript TotalAoaScript(const PlotInput& in, const std::filesystem::path& out) {
  std::ostringstream b;
  const std::string traj = "ARG1";
  b << "set title ARG4.\": total angle of attack" << (HasCrossing(in) ? " through roll resonance" : "")
    << "\" noenhanced\n"
    << "set xlabel \"time (s)\"\nset ylabel \"total angle of attack (deg)\"\n"
    << "set grid\nset yrange [0:*]\n";
  if (!in.resonance) {
    b << "unset key\nplot " << traj << " skip 1 using " << in.columns.time << ":" << in.columns.total_aoa
      << " with lines linewidth 2 linecolor rgb \"" << kBlue << "\" title \"simulated\"\n";
    return RunFolderScript(in, out, "total_aoa", "", b.str(), 1280, 760);
  }
  // The legend below the axes: the crossings' labels sit at the top of the plot.
  b << "set offsets 0, 0, graph 0.15, 0\nset bmargin 9\n"
    << "set key at screen 0.5, screen 0.015 center bottom horizontal maxrows 3 box spacing 1.2\n";
  const std::string res = "ARG2";
  b << EventMarks(in, true);
  b << "plot " << traj << " skip 1 using " << in.columns.time << ":" << in.columns.total_aoa
    << " with lines linewidth 2 linecolor rgb \"" << kBlue << "\" title \"simulated\", \\\n"
    << "  " << res << " skip 1 using 1:(column(" << Col(kResTrimAmplification) << ")*column("
    << Col(kResTrimAngle) << ")) with lines linewidth 1.5 dashtype 3 linecolor rgb \"" << kGrey
    << "\" title \"steady trim at the current spin, |K_3/δ| δ\"";
  if (!in.events.empty()) {
    b << ", \\\n  $events using 1:3 with points pointtype 6 pointsize 2.2 linewidth 2 "
         "linecolor rgb \"black\" title \"simulated peak after the event\", \\\n"
      << "  $events using 1:4 with points pointtype 9 pointsize 2.2 linecolor rgb \"" << kRed
      << "\" title \"predicted peak, passage R(κ) δ/(2ζ_e)\", \\\n"
      << "  $events using 1:5 with points pointtype 8 pointsize 2.2 linewidth 2 linecolor rgb \""
      << kOrange << "\" title \"steady resonance δ/(2ζ_e)\"";
  }
  b << "\n";
  return RunFolderScript(in, out, "total_aoa", EventsBlock(in), b.str(), 1280, 840);
}

PlotScript ResonanceScript(const PlotInput& in, const std::filesystem::path& out) {
  std::ostringstream b;
  const std::string res = "ARG2";
  b << "set multiplot layout 2,1 title ARG4.\": roll resonance diagram\" noenhanced\n"
    << "set grid\nset key below horizontal maxrows 2 spacing 1.2\nset lmargin 12\n"
    << EventMarks(in, true)
    << "set ylabel \"rate (rad/s)\"\nset yrange [0:*]\n"
    << "plot " << res << " skip 1 using 1:(abs(column(" << Col(kResSpin)
    << "))) with lines linewidth 2 linecolor rgb \"" << kBlue << "\" title \"spin |p|\", \\\n"
    << "  " << res << " skip 1 using 1:" << Col(kResResonantSpin)
    << " with lines linewidth 2 linecolor rgb \"" << kRed
    << "\" title \"resonant spin p_r = ω_n / √(1 − I_x/I_y)\", \\\n"
    << "  " << res << " skip 1 using 1:" << Col(kResPitchFrequency)
    << " with lines linewidth 1.2 dashtype 2 linecolor rgb \"" << kOrange
    << "\" title \"non-rolling pitch frequency ω_n\", \\\n"
    << "  " << res << " skip 1 using 1:" << Col(kResSteadySpin)
    << " with lines linewidth 1.2 dashtype 3 linecolor rgb \"" << kGrey
    << "\" title \"steady spin of the roll drive p_{ss}\"\n"
    << "unset label\nunset object\n"
    << "set object 100 rect from graph 0, first " << Num(in.band.low) << " to graph 1, first "
    << Num(in.band.high) << " behind fillcolor rgb \"" << kBand
    << "\" fillstyle solid 1.0 noborder\n"
    << "set xlabel \"time (s)\"\nset ylabel \"spin ratio σ = |p| / p_r\"\n"
    << "plot " << res << " skip 1 using 1:" << Col(kResSpinRatio)
    << " with lines linewidth 2 linecolor rgb \"" << kBlue << "\" title \"σ\", \\\n"
    << "  1 with lines linewidth 1.5 dashtype 2 linecolor rgb \"" << kRed << "\" title \"σ = 1 (band "
    << Num(in.band.low) << " – " << Num(in.band.high) << " shaded)\"\n"
    << "unset multiplot\n";
  return RunFolderScript(in, out, "resonance", "", b.str(), 1280, 1000);
}

PlotScript RosetteScript(const PlotInput& in, const std::filesystem::path& out) {
  std::ostringstream b;
  b << "set size ratio -1\nset grid\n"
    << (in.events.empty() ? "unset key\n" : "set key below horizontal box opaque\n") << kTimePalette;
  if (!in.resonance) {
    b << "set title ARG4.\": α-β rosette (integration-frame axes)\" noenhanced\n"
      << "set xlabel \"sideslip β (deg)\"\nset ylabel \"angle of attack α (deg)\"\n"
      << "plot ARG1 skip 1 using " << in.columns.sideslip << ":"
      << in.columns.aoa << ":" << in.columns.time
      << " with lines linecolor palette linewidth 1.2 notitle\n";
    return RunFolderScript(in, out, "rosette", "", b.str(), 1000, 920);
  }
  b << "set title ARG4.\": α-β rosette, fixed-plane (non-rolling) axes\" noenhanced\n"
    << "set xlabel \"sideslip β, nose left of the air velocity (deg)\"\n"
    << "set ylabel \"angle of attack α, nose above the air velocity (deg)\"\n"
    << "plot ARG2 skip 1 using " << Col(kResSideslipFixedPlane)
    << ":" << Col(kResAoaFixedPlane) << ":1 with lines linecolor palette linewidth 1.2 notitle";
  if (!in.events.empty())
    b << ", \\\n  $events using 6:7 with points pointtype 7 pointsize 1.8 linecolor rgb \"black\" "
         "title \"at σ = 1 (or nearest approach)\", \\\n"
         "  $events using 8:9 with points pointtype 6 pointsize 2.4 linewidth 2 linecolor rgb "
         "\"black\" title \"simulated peak after it\"";
  b << "\n";
  return RunFolderScript(in, out, "rosette", EventsBlock(in), b.str(), 1000, 920);
}

}  // namespace

PlotScript RunFolderScript(const PlotInput& in, const std::filesystem::path& out, const std::string& name,
                           const std::string& prelude, const std::string& body, int width, int height) {
  const std::vector<std::string> defaults = {RelativeTo(in.trajectory, out), RelativeTo(in.resonance, out),
                                             name, in.title};
  return {name, GnuplotScriptText(name, kArguments, defaults, prelude, body, width, height),
          {in.trajectory.string(), in.resonance ? in.resonance->string() : std::string(),
           std::filesystem::absolute(out / name).string(), in.title}};
}

std::string RelativeTo(const std::optional<std::filesystem::path>& file, const std::filesystem::path& out) {
  if (!file) return "";
  return std::filesystem::absolute(*file).lexically_normal().lexically_relative(
      std::filesystem::absolute(out).lexically_normal()).generic_string();
}

std::string GnuplotScriptText(const std::string& name, const std::string& arguments,
                              const std::vector<std::string>& defaults, const std::string& prelude,
                              const std::string& body, int width, int height) {
  std::ostringstream s;
  s << "# sixdof plot: " << name << " (generated). Names and paths are arguments, never part\n"
    << "# of the script: gnuplot -c " << name << ".gp " << arguments << "\n"
    << "# Run without arguments from this script's folder, it reads the files named below.\n";
  const auto safe = [](const std::string& v) {
    return !v.empty() && v.front() != '<' && v.front() != '|' &&
           std::all_of(v.begin(), v.end(), [](char c) {
             return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' || c == '/';
           });
  };
  for (std::size_t i = 0; i < defaults.size(); ++i)
    if (safe(defaults[i])) s << "if (ARGC < " << i + 1 << ") ARG" << i + 1 << " = \"" << defaults[i] << "\"\n";
  s << prelude;
  for (const char* format : {"png", "svg"}) {
    s << "reset\n";
    if (std::string(format) == "png")
      s << "set terminal pngcairo size " << width << "," << height
        << " enhanced font \"DejaVu Sans,12\" linewidth 1.2\n";
    else
      s << "set terminal svg size " << width << "," << height
        << " enhanced font \"DejaVu Sans,12\" linewidth 1.2 background \"white\"\n";
    s << "set output ARG3.\"." << format << "\"\n"
      << "set datafile separator \",\"\n"
      << "set style textbox opaque noborder\n"
      << body;
  }
  s << "unset output\n";
  return s.str();
}

std::string AxisLabel(std::string name) {
  static const std::pair<const char*, const char*> kUnits[] = {
      {"_deg", "deg"},     {"_radps", "rad/s"}, {"_mps2", "m/s²"}, {"_mps", "m/s"}, {"_kgpm3", "kg/m³"},
      {"_kgm2", "kg m²"}, {"_nm", "N m"},      {"_n", "N"},       {"_pa", "Pa"},   {"_kg", "kg"},
      {"_k", "K"},        {"_m", "m"},         {"_s", "s"}};
  std::string unit;
  for (const auto& [suffix, text] : kUnits) {
    const std::string tail(suffix);
    if (name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0) {
      name.resize(name.size() - tail.size());
      unit = text;
      break;
    }
  }
  std::replace(name.begin(), name.end(), '_', ' ');
  return unit.empty() ? name : name + " (" + unit + ")";
}

std::vector<std::string> ReadCsvHeader(const std::filesystem::path& file, const std::string& expected) {
  std::ifstream in(file);
  std::string header;
  if (!in || !std::getline(in, header)) throw InputError(InputIssue{file.string(), "", 1, "", expected});
  return SplitCsvLine(header);
}

TrajectoryColumns ReadTrajectoryColumns(const std::filesystem::path& path) {
  const std::vector<std::string> names =
      ReadCsvHeader(path, "a trajectory.csv written by sixdof run (empty or unreadable)");
  TrajectoryColumns columns;
  std::vector<InputIssue> issues;
  const auto find = [&](const char* name, int* column, bool required) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) *column = static_cast<int>(i) + 1;
    if (*column == 0 && required)
      issues.push_back({path.string(), name, 1, "",
                        "a column of that name in the header (trajectory.csv of sixdof run)"});
  };
  find("time_s", &columns.time, true);
  find("total_aoa_deg", &columns.total_aoa, true);
  find("aoa_deg", &columns.aoa, true);
  find("sideslip_deg", &columns.sideslip, true);
  // The flight figures' columns: a figure whose columns `--columns` left out is not drawn.
  find("altitude_m", &columns.altitude, false);
  find("downrange_m", &columns.downrange, false);
  find("mach", &columns.mach, false);
  find("airspeed_mps", &columns.airspeed, false);
  find("p_radps", &columns.spin, false);
  if (!issues.empty()) throw InputError(issues);
  return columns;
}


std::vector<PlotScript> MakePlotScripts(const PlotInput& input, const std::filesystem::path& out_dir) {
  std::vector<PlotScript> scripts;
  scripts.push_back(TotalAoaScript(input, out_dir));
  if (input.resonance) scripts.push_back(ResonanceScript(input, out_dir));
  scripts.push_back(RosetteScript(input, out_dir));
  for (PlotScript& s : MakeFlightPlotScripts(input, out_dir)) scripts.push_back(std::move(s));
  return scripts;
}

}  // namespace sixdof::cli
