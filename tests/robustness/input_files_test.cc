// Issue #15 items 4, 6 and 10 for files named inside input files: a reference never leaves the
// referring file's folder without --allow-outside-paths; a device, FIFO or oversized file is
// refused before it is read; a message never echoes a foreign file's content; a MEMTAB file with
// a second table is an error, not a silently ignored table. Each: exit 2, nothing written.

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

/// problems/basic_finner/problem.toml in `dir` with its [aero.cx] section read from `table`.
fs::path FinnerWithCxFile(const fs::path& dir, const std::string& table, const std::string& extra = "") {
  std::string text = ReadFile(SourceDir() / "problems/basic_finner/problem.toml");
  const std::string section = "[aero.cx]\n";
  const std::size_t at = text.find(section);
  const std::size_t end = text.find("\n[", at + section.size());
  text.replace(at, end - at, section + "file = \"" + table + "\"\n" + extra);
  const fs::path file = dir / "problem.toml";
  std::ofstream(file) << text;
  return file;
}

CommandResult RunProblemFile(const fs::path& problem, const fs::path& out, const std::string& flags = "") {
  return RunSixdof("run " + problem.string() + " --quiet --out " + out.string() + " " + flags);
}

TEST(InputFiles, AReferenceOutsideTheFolderIsRefused) {
  const fs::path dir = FreshTempDir("input_outside");
  const fs::path out = dir / "out";
  const CommandResult r = RunProblemFile(FinnerWithCxFile(dir, "../../../../../../../../etc/passwd"), out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("aero.cx.file"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("expected a file inside"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--allow-outside-paths"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("root:"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  // Absolute paths too.
  const CommandResult absolute = RunProblemFile(FinnerWithCxFile(dir, "/etc/passwd"), out);
  EXPECT_EQ(absolute.exit_code, 2) << absolute.output;
  EXPECT_NE(absolute.output.find("expected a file inside"), std::string::npos) << absolute.output;
}

TEST(InputFiles, AForeignFileIsNotEchoed) {
  const fs::path dir = FreshTempDir("input_echo");
  const CommandResult r =
      RunProblemFile(FinnerWithCxFile(dir, "/etc/passwd", "format = \"csv\"\n"), dir / "out", "--allow-outside-paths");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/etc/passwd"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("root:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("is this a CSV table?"), std::string::npos) << r.output;
}

TEST(InputFiles, ADeviceAFifoAndAnOversizedFileAreRefusedUnread) {
  const fs::path dir = FreshTempDir("input_device");
  const CommandResult zero =
      RunProblemFile(FinnerWithCxFile(dir, "/dev/zero", "format = \"csv\"\n"), dir / "out", "--allow-outside-paths");
  EXPECT_EQ(zero.exit_code, 2) << zero.output;
  EXPECT_NE(zero.output.find("regular file"), std::string::npos) << zero.output;
  ASSERT_EQ(mkfifo((dir / "pipe.csv").c_str(), 0600), 0);
  const CommandResult fifo = RunProblemFile(FinnerWithCxFile(dir, "pipe.csv"), dir / "out");
  EXPECT_EQ(fifo.exit_code, 2) << fifo.output;
  EXPECT_NE(fifo.output.find("regular file"), std::string::npos) << fifo.output;
  // The problem file itself over --max-input-bytes.
  const CommandResult big = RunSixdof("run problems/basic_finner/problem.toml --quiet --max-input-bytes 1000 --out " +
                                      (dir / "out").string());
  EXPECT_EQ(big.exit_code, 2) << big.output;
  EXPECT_NE(big.output.find("of at most 1000 bytes"), std::string::npos) << big.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(InputFiles, AMemtabFileWithASecondTableIsAnError) {
  const fs::path dir = FreshTempDir("input_memtab");
  const std::string table = "    0    1    1    3\n         1.0         2.0         3.0\n"
                            "         0.1         0.2         0.3\n";
  std::ofstream(dir / "cx.cards") << table << table;
  const CommandResult r = RunProblemFile(FinnerWithCxFile(dir, "cx.cards"), dir / "out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("a MEMTAB file holding one table"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("card 4"), std::string::npos) << r.output;
  // One table reads.
  std::ofstream(dir / "cx.cards") << table;
  EXPECT_EQ(RunProblemFile(FinnerWithCxFile(dir, "cx.cards"), dir / "out").exit_code, 0);
}

TEST(InputFiles, OptimizationAndFitReferencesStayInTheirFolder) {
  const fs::path dir = FreshTempDir("input_refs");
  std::ofstream(dir / "optimize.toml")
      << "[optimization]\nproblem = \"" << (SourceDir() / "problems/demo/finner_coast.toml").string()
      << "\"\n[[variables]]\npath = \"aero.drag_coefficient\"\nlower = 0.1\nupper = 1.0\n"
         "[[objective]]\nmetric = \"flight_time_s\"\n";
  const CommandResult opt = RunSixdof("optimize " + (dir / "optimize.toml").string() + " --quiet --out " +
                                      (dir / "out").string());
  EXPECT_EQ(opt.exit_code, 2) << opt.output;
  EXPECT_NE(opt.output.find("optimization.problem"), std::string::npos) << opt.output;
  EXPECT_NE(opt.output.find("expected a file inside"), std::string::npos) << opt.output;
  fs::copy(SourceDir() / "problems/fit/gps_coast", dir / "fit");
  std::string fit = ReadFile(dir / "fit" / "fit.toml");
  const std::string key = "measurements = \"coast.csv\"";
  ASSERT_NE(fit.find(key), std::string::npos);
  fit.replace(fit.find(key), key.size(), "measurements = \"../../coast.csv\"");
  std::ofstream(dir / "fit" / "fit.toml") << fit;
  const CommandResult f = RunSixdof("fit " + (dir / "fit" / "fit.toml").string() + " --quiet --out " +
                                    (dir / "out").string());
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_NE(f.output.find("measurements"), std::string::npos) << f.output;
  EXPECT_NE(f.output.find("expected a file inside"), std::string::npos) << f.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace sixdof::testing
