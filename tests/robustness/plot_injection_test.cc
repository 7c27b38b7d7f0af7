// Issue #15 item 1: no name, path or file content reaches a shell or gnuplot's command line.
// A problem name and a result folder full of gnuplot and shell metacharacters (back-quotes,
// $(...), system(...), pipes, quotes) are plotted; no command may run, and the figures are drawn.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

std::string ShellQuoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}


/// Every file named PWNED* below `dir` (a command that ran would have made one).
std::vector<std::string> Traces(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.path().filename().string().rfind("PWNED", 0) == 0) found.push_back(entry.path().string());
  return found;
}

TEST(PlotInjection, NamesAndFoldersWithMetacharactersRunNoCommand) {
  SIXDOF_REQUIRE_GNUPLOT();
  const fs::path root = FreshTempDir("plot_injection");
  // Commands are relative to the working directory (root), so a trace lands inside root.
  const std::string name = "x`touch PWNED1`$(touch PWNED2)\\\" system(\\\"touch PWNED3\\\") '";
  std::ifstream in(fs::path(SIXDOF_SOURCE_DIR) / "problems/demo/finner_coast.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string original = "name = \"finner_coast\"";
  const std::size_t at = text.find(original);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, original.size(), "name = \"" + name + "\"");
  {
    std::ofstream out(root / "p.toml");
    out << text;
  }
  const fs::path result = root / "r`touch PWNED4`$(touch PWNED5)|touch PWNED6;'\"";
  const std::string cd = "cd " + ShellQuoted(root.string()) + " && " + ShellQuoted(CliPath().string());
  const CommandResult run = RunCommand(cd + " run p.toml --resonance --quiet --set termination.time_s=0.5 --out " +
                                       ShellQuoted(result.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const CommandResult plot = RunCommand(cd + " plot " + ShellQuoted(result.string()) + " --quiet");
  EXPECT_EQ(plot.exit_code, 0) << plot.output;
  EXPECT_TRUE(Traces(root).empty()) << Traces(root).front();
  for (const char* figure : {"total_aoa.png", "resonance.svg", "rosette.png"})
    EXPECT_GT(fs::file_size(result / "plots" / figure), 1000u) << figure;
  // No script holds the name or a path: they are gnuplot arguments.
  for (const char* script : {"total_aoa.gp", "resonance.gp", "rosette.gp"}) {
    const std::string gp = ReadFile(result / "plots" / script);
    EXPECT_EQ(gp.find("PWNED"), std::string::npos) << script;
    EXPECT_EQ(gp.find(root.string()), std::string::npos) << script;
  }
  // The title is the name as written (decoded from summary.json), not cut at its quote.
  EXPECT_NE(ReadFile(result / "plots" / "total_aoa.svg").find("system("), std::string::npos);
}

TEST(PlotInjection, TamperedFitResidualsAreRejected) {
  SIXDOF_REQUIRE_GNUPLOT();
  const fs::path dir = FreshTempDir("plot_injection_fit");
  {
    std::ofstream(dir / "fit.json") << "{}\n";
    std::ofstream residuals(dir / "residuals.csv");
    residuals << "flight,column,time_s,measured,fitted,residual,sigma,normalized_residual\n"
              << "a`touch PWNED7`,altitude_m,0,1,1,0,1,0\n";
  }
  const CommandResult plot = RunSixdof("plot " + ShellQuoted(dir.string()) + " --quiet");
  EXPECT_EQ(plot.exit_code, 2) << plot.output;
  EXPECT_NE(plot.output.find("residuals.csv"), std::string::npos) << plot.output;
  EXPECT_TRUE(Traces(dir).empty());
  EXPECT_TRUE(Traces(SIXDOF_SOURCE_DIR).empty());
  EXPECT_FALSE(fs::exists(dir / "plots"));
}

}  // namespace
}  // namespace sixdof::testing
