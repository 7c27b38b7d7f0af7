#include "cli/gnuplot_runner.h"

#include <fstream>
#include <iostream>
#include <stdexcept>

#include "cli/exit_codes.h"
#include "cli/process.h"

namespace sixdof::cli {

int RunGnuplotScripts(const std::string& gnuplot, const std::filesystem::path& out_dir,
                      const std::vector<PlotScript>& scripts, bool quiet) {
  std::string version;
  if (RunProgram({gnuplot, "--version"}, &version) != 0) {
    std::cerr << "sixdof plot: gnuplot is needed to draw the plots and '" << gnuplot
              << "' could not be run.\nInstall it (Debian/Ubuntu): apt-get install gnuplot-nox\n";
    return kExitInputError;
  }
  std::filesystem::create_directories(out_dir);
  for (const PlotScript& script : scripts) {
    const std::filesystem::path file = out_dir / (script.name + ".gp");
    {
      std::ofstream gp(file, std::ios::binary | std::ios::trunc);
      gp << script.text;
      if (!gp) throw std::runtime_error("cannot write " + file.string());
    }
    std::vector<std::string> argv = {gnuplot, "-c", file.string()};
    argv.insert(argv.end(), script.args.begin(), script.args.end());
    std::string log;
    if (RunProgram(argv, &log) != 0) {
      std::cerr << "sixdof plot: gnuplot failed on " << file.string() << ":\n" << log;
      return kExitFailure;
    }
  }
  if (!quiet) {
    std::cout << "sixdof plot: wrote";
    for (const PlotScript& script : scripts) std::cout << " " << script.name << ".{png,svg}";
    std::cout << " to " << out_dir.string() << "\n";
  }
  return kExitOk;
}

}  // namespace sixdof::cli
