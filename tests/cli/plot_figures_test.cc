// The standard figures of `sixdof plot` (issue #14 item 7): the flight figures, titles that say
// what happened, figures written as one set that never replaces a file another command wrote,
// and scripts that redraw from a moved folder. Basic Finner, ~0.3 s per run.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

const char* const kFinner = "problems/basic_finner/problem.toml";
const char* const kCoast = "problems/demo/finner_coast.toml --set termination.time_s=5";

bool Drawn(const fs::path& plots, const std::string& name) {
  return ReadFile(plots / (name + ".png")).substr(1, 3) == "PNG" &&
         ReadFile(plots / (name + ".svg")).find("<svg") != std::string::npos;
}

TEST(PlotFigures, TheFlightFiguresAndTitlesThatSayWhatHappened) {
  SIXDOF_REQUIRE_GNUPLOT();
  const fs::path crossing = FreshTempDir("plot_figures_crossing"), none = FreshTempDir("plot_figures_none");
  ASSERT_EQ(RunSixdof(std::string("run ") + kFinner + " --resonance --quiet --out " + crossing.string()).exit_code, 0);
  ASSERT_EQ(RunSixdof(std::string("run ") + kCoast + " --resonance --quiet --out " + none.string()).exit_code, 0);
  for (const fs::path& dir : {crossing, none}) {
    const CommandResult r = RunSixdof("plot " + dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* name : {"trajectory", "speed", "spin"}) EXPECT_TRUE(Drawn(dir / "plots", name)) << name;
  }
  // The Basic Finner crosses resonance (twice); the demo coast never reaches it.
  EXPECT_NE(ReadFile(crossing / "plots/total_aoa.gp").find("through roll resonance"), std::string::npos);
  EXPECT_EQ(ReadFile(none / "plots/total_aoa.gp").find("through roll resonance"), std::string::npos);
  // No legend box without an entry: the demo's rosette has no event to mark.
  EXPECT_NE(ReadFile(none / "plots/rosette.gp").find("unset key"), std::string::npos);
  EXPECT_NE(ReadFile(crossing / "plots/rosette.gp").find("set key below"), std::string::npos);
  // The spin figure carries the resonant spin when resonance.csv is there.
  EXPECT_NE(ReadFile(crossing / "plots/spin.gp").find("resonant spin p_r"), std::string::npos);
}

TEST(PlotFigures, ACoarseOutputThatWouldAliasTheRosetteIsNamed) {
  SIXDOF_REQUIRE_GNUPLOT();
  // The Basic Finner's modes turn at ~117 rad/s: 54 samples per cycle at the problem's 1 ms,
  // 3.9 at 10 ms.
  const fs::path fine = FreshTempDir("plot_figures_fine"), coarse = FreshTempDir("plot_figures_coarse");
  ASSERT_EQ(RunSixdof(std::string("run ") + kFinner + " --resonance --quiet --out " + fine.string()).exit_code, 0);
  ASSERT_EQ(RunSixdof(std::string("run ") + kFinner + " --resonance --set output.every_s=0.01 --quiet --out " +
                      coarse.string()).exit_code, 0);
  const CommandResult a = RunSixdof("plot " + fine.string()), b = RunSixdof("plot " + coarse.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(a.output.find("samples per cycle"), std::string::npos) << a.output;
  EXPECT_NE(b.output.find("the rosette has 3.9 samples per cycle"), std::string::npos) << b.output;
}

TEST(PlotFigures, AFigureWhoseColumnsWereLeftOutIsNotDrawn) {
  SIXDOF_REQUIRE_GNUPLOT();
  const fs::path dir = FreshTempDir("plot_figures_columns");
  ASSERT_EQ(RunSixdof(std::string("run ") + kCoast + " --columns time_s,total_aoa_deg,aoa_deg,sideslip_deg,mach "
                      "--quiet --out " + dir.string()).exit_code, 0);
  const CommandResult r = RunSixdof("plot " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(Drawn(dir / "plots", "total_aoa"));
  for (const char* name : {"trajectory", "speed", "spin"}) EXPECT_FALSE(fs::exists(dir / "plots" / (std::string(name) + ".png"))) << name;
}

TEST(PlotFigures, NeverReplacesAFigureAnotherCommandWrote) {
  SIXDOF_REQUIRE_GNUPLOT();
  const fs::path dir = FreshTempDir("plot_figures_foreign");
  ASSERT_EQ(RunSixdof(std::string("run ") + kCoast + " --quiet --out " + dir.string()).exit_code, 0);
  fs::create_directories(dir / "plots");
  { std::ofstream(dir / "plots/total_aoa.svg") << "<svg>someone else's</svg>"; }
  const CommandResult r = RunSixdof("plot " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((dir / "plots").string()), std::string::npos) << r.output;
  EXPECT_EQ(ReadFile(dir / "plots/total_aoa.svg"), "<svg>someone else's</svg>");
  EXPECT_FALSE(fs::exists(dir / "plots/rosette.png"));
}

TEST(PlotFigures, ASummaryThatIsNotAFileIsRefusedNotRead) {
  const fs::path dir = FreshTempDir("plot_figures_device");
  ASSERT_EQ(RunSixdof(std::string("run ") + kCoast + " --quiet --out " + dir.string()).exit_code, 0);
  fs::remove(dir / "summary.json");
  fs::create_symlink("/dev/zero", dir / "summary.json");  // read whole, it would never end
  const CommandResult r = RunSixdof("plot " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("summary.json: expected a summary.json written by sixdof that is a regular file"),
            std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "plots"));
}

TEST(PlotFigures, ASummaryThatIsNotJsonIsNamedWithItsLine) {
  const fs::path dir = FreshTempDir("plot_figures_not_json");
  ASSERT_EQ(RunSixdof(std::string("run ") + kCoast + " --quiet --out " + dir.string()).exit_code, 0);
  { std::ofstream(dir / "summary.json") << "{\n  \"problem\": \"secret\n}\n"; }  // a string left open
  const CommandResult r = RunSixdof("plot " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("summary.json:3: expected summary.json written by sixdof (valid JSON"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("secret"), std::string::npos) << "the content of a file that is not valid is not echoed";
  EXPECT_FALSE(fs::exists(dir / "plots"));
}

TEST(PlotFigures, ARedrawReplacesItsOwnFiguresAndRemovesTheOnesItNoLongerDraws) {
  SIXDOF_REQUIRE_GNUPLOT();
  const fs::path dir = FreshTempDir("plot_figures_redraw");
  ASSERT_EQ(RunSixdof(std::string("run ") + kFinner + " --resonance --quiet --out " + dir.string()).exit_code, 0);
  ASSERT_EQ(RunSixdof("plot " + dir.string() + " --quiet").exit_code, 0);
  ASSERT_TRUE(Drawn(dir / "plots", "resonance"));
  // The same folder run again without --resonance: no resonance.csv, so no resonance diagram.
  ASSERT_EQ(RunSixdof(std::string("run ") + kFinner + " --quiet --out " + dir.string()).exit_code, 0);
  ASSERT_EQ(RunSixdof("plot " + dir.string() + " --quiet").exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "plots/resonance.png"));
  EXPECT_FALSE(fs::exists(dir / "plots/resonance.gp"));
  EXPECT_TRUE(Drawn(dir / "plots", "rosette"));
}

TEST(PlotFigures, TheScriptsRedrawAMovedFolderWithoutArguments) {
  SIXDOF_REQUIRE_GNUPLOT();
  const fs::path dir = FreshTempDir("plot_figures_moved"), moved = FreshTempDir("plot_figures_moved_to") / "result";
  ASSERT_EQ(RunSixdof(std::string("run ") + kFinner + " --resonance --quiet --out " + dir.string()).exit_code, 0);
  ASSERT_EQ(RunSixdof("plot " + dir.string() + " --quiet").exit_code, 0);
  fs::rename(dir, moved);
  for (const char* name : {"total_aoa", "resonance", "rosette", "trajectory", "speed", "spin"}) {
    fs::remove(moved / "plots" / (std::string(name) + ".png"));
    const CommandResult r = RunCommand("cd " + (moved / "plots").string() + " && gnuplot -c " + name + ".gp");
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.output;
    EXPECT_TRUE(Drawn(moved / "plots", name)) << name;
  }
}

}  // namespace
}  // namespace sixdof::testing
