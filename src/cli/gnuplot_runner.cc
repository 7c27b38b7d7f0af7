#include "cli/gnuplot_runner.h"

#include <stdlib.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "cli/exit_codes.h"
#include "cli/process.h"
#include "sixdof/core/error.h"
#include "sixdof/core/output_set.h"

namespace sixdof::cli {
namespace {

namespace fs = std::filesystem;

/// A private folder under the system's temporary directory, removed with its content.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::string pattern = (fs::temp_directory_path() / "sixdof-plot-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot create a temporary folder " + pattern);
    path_ = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string ReadBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("gnuplot wrote no " + file.filename().string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool GnuplotRuns(const std::string& gnuplot) {
  std::string version;
  return RunProgram({gnuplot, "--version"}, &version) == 0;
}

}  // namespace

int RunGnuplotScripts(const std::string& gnuplot, const fs::path& out_dir,
                      const std::vector<PlotScript>& scripts, bool quiet) {
  if (!GnuplotRuns(gnuplot)) {
    std::cerr << "sixdof plot: gnuplot is needed to draw the plots and '" << gnuplot
              << "' could not be run.\nInstall it (Debian/Ubuntu): apt-get install gnuplot-nox\n";
    return kExitInputError;
  }
  OutputSet files(out_dir);
  files.Lock();  // busy, or holding figures another command wrote: refused before gnuplot runs
  const TemporaryFolder work;
  for (const PlotScript& script : scripts) {
    const fs::path file = work.path() / (script.name + ".gp");
    {
      std::ofstream gp(file, std::ios::binary | std::ios::trunc);
      gp << script.text;
      if (!gp) throw std::runtime_error("cannot write " + file.string());
    }
    std::vector<std::string> argv = {gnuplot, "-c", file.string()};
    argv.insert(argv.end(), script.args.begin(), script.args.end());
    if (argv.size() > 5) argv[5] = (work.path() / script.name).string();  // ARG3: the output stem
    std::string log;
    if (RunProgram(argv, &log) != 0) {
      std::cerr << "sixdof plot: gnuplot failed on " << script.name << ".gp (nothing written):\n" << log;
      return kExitFailure;
    }
    files.Add(script.name + ".gp", script.text);
    for (const char* format : {".png", ".svg"})
      files.Add(script.name + format, ReadBytes(work.path() / (script.name + format)));
  }
  files.Commit();
  if (!quiet) {
    std::cout << "sixdof plot: wrote";
    for (const PlotScript& script : scripts) std::cout << " " << script.name << ".{png,svg}";
    std::cout << " to " << out_dir.string() << "\n";
  }
  return kExitOk;
}

int DrawPlotsAfter(const std::string& command, const std::function<int()>& draw, bool quiet) {
  if (!GnuplotRuns("gnuplot")) {
    if (!quiet)
      std::cerr << command << ": gnuplot not found: no plots (apt-get install gnuplot-nox; then sixdof plot DIR)\n";
    return kExitInputError;
  }
  try {
    return draw();
  } catch (const std::exception& e) {  // the result is written: its plots do not fail the command
    std::cerr << command << ": no plots: " << e.what() << "\n";
    return dynamic_cast<const InputError*>(&e) ? kExitInputError : kExitFailure;
  }
}

}  // namespace sixdof::cli
