// The flight figures of `sixdof plot` (cli/plot_scripts.h): trajectory, speed and spin, each
// drawn when trajectory.csv has its columns. Axis units are chosen by gnuplot from the data
// (stats), so the script holds no number read from a file.

#include <sstream>

#include "cli/plot_scripts.h"

namespace sixdof::cli {
namespace {

using namespace run_figure;

std::string C(int column) { return "column(" + std::to_string(column) + ")"; }

/// Altitude against downrange in m, or km when either passes 5 km.
PlotScript TrajectoryScript(const PlotInput& in, const std::filesystem::path& out) {
  const TrajectoryColumns& c = in.columns;
  std::ostringstream b;
  b << "stats ARG1 skip 1 using " << c.altitude << " nooutput name \"ALT\"\n"
    << "stats ARG1 skip 1 using " << c.downrange << " nooutput name \"DR\"\n"
    << "u = (ALT_max > 5000 || DR_max > 5000 || DR_min < -5000) ? 1000.0 : 1.0\n"
    << "unit = (u > 1) ? \"km\" : \"m\"\n"
    << "set title ARG4.\": altitude against downrange\" noenhanced\n"
    << "set xlabel \"downrange along the launch azimuth (\".unit.\")\"\n"
    << "set ylabel \"altitude above the ellipsoid (\".unit.\")\"\n"
    << "set grid\nunset key\n" << kTimePalette
    << "plot ARG1 skip 1 using (" << C(c.downrange) << "/u):(" << C(c.altitude) << "/u):" << c.time
    << " with lines linecolor palette linewidth 2.5 notitle\n";
  return RunFolderScript(in, out, "trajectory", "", b.str(), 1280, 760);
}

/// Mach number (top) and airspeed (bottom) against time.
PlotScript SpeedScript(const PlotInput& in, const std::filesystem::path& out) {
  const TrajectoryColumns& c = in.columns;
  std::ostringstream b;
  b << "set multiplot layout 2,1 title ARG4.\": Mach number and airspeed\" noenhanced\n"
    << "set grid\nunset key\nset lmargin 12\n"
    << "set ylabel \"Mach number\"\nset format x \"\"\n"
    << "plot ARG1 skip 1 using " << c.time << ":" << c.mach << " with lines linewidth 2 linecolor rgb \""
    << kBlue << "\" notitle\n"
    << "set format x\nset xlabel \"time (s)\"\nset ylabel \"airspeed (m/s)\"\n"
    << "plot ARG1 skip 1 using " << c.time << ":" << c.airspeed << " with lines linewidth 2 linecolor rgb \""
    << kRed << "\" notitle\n"
    << "unset multiplot\n";
  return RunFolderScript(in, out, "speed", "", b.str(), 1280, 900);
}

/// |p| against time; with resonance.csv the
/// resonant spin p_r and the roll drive's steady spin p_ss beside it.
PlotScript SpinScript(const PlotInput& in, const std::filesystem::path& out) {
  const TrajectoryColumns& c = in.columns;
  std::ostringstream b;
  b << "set title ARG4.\": spin rate" << (in.resonance ? " and the resonant spin" : "")
    << "\" noenhanced\n"
    << "set xlabel \"time (s)\"\nset ylabel \"spin rate |p| (rad/s)\"\n"
    << "set yrange [0:*]\nset grid\n"
    << (in.resonance ? "set key top right box opaque spacing 1.3\n" : "unset key\n")
    << "plot ARG1 skip 1 using " << c.time << ":(abs(" << C(c.spin) << ")) with lines linewidth 2 linecolor rgb \""
    << kBlue << "\" title \"spin |p|\"";
  if (in.resonance) {
    const int time = static_cast<int>(kResTime) + 1, p_r = static_cast<int>(kResResonantSpin) + 1,
              p_ss = static_cast<int>(kResSteadySpin) + 1;
    b << ", \\\n  ARG2 skip 1 using " << time << ":" << p_r << " with lines linewidth 2 linecolor rgb \""
      << kRed << "\" title \"resonant spin p_r = ω_n / √(1 − I_x/I_y)\", \\\n"
      << "  ARG2 skip 1 using " << time << ":" << p_ss
      << " with lines linewidth 1.5 dashtype 2 linecolor rgb \"" << kGrey
      << "\" title \"steady spin of the roll drive p_{ss}\"";
  }
  b << "\n";
  return RunFolderScript(in, out, "spin", "", b.str(), 1280, 760);
}

}  // namespace

std::vector<PlotScript> MakeFlightPlotScripts(const PlotInput& in, const std::filesystem::path& out_dir) {
  const TrajectoryColumns& c = in.columns;
  std::vector<PlotScript> scripts;
  if (c.time == 0) return scripts;
  if (c.altitude != 0 && c.downrange != 0) scripts.push_back(TrajectoryScript(in, out_dir));
  if (c.mach != 0 && c.airspeed != 0) scripts.push_back(SpeedScript(in, out_dir));
  if (c.spin != 0) scripts.push_back(SpinScript(in, out_dir));
  return scripts;
}

}  // namespace sixdof::cli
