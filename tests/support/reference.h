#pragma once
// Locating the reference data of ../shared (NESC check cases, atmosphere tables, the report).

#include <filesystem>
#include <string>

namespace sixdof::testing {

/// SIXDOF_REFERENCE_DIR from the environment, else ../shared beside the repository root.
std::filesystem::path ReferenceDir();

/// ReferenceDir() / relative, or an empty path when it does not exist.
std::filesystem::path FindReference(const std::string& relative);

/// Whether the environment variable `name` is "1": CI sets SIXDOF_REQUIRE_REFERENCE_DATA and
/// SIXDOF_REQUIRE_GNUPLOT, so that a test that would skip for want of them fails instead.
bool Required(const char* name);

/// Whether gnuplot runs.
bool GnuplotAvailable();

/// The repository root (for problems/ files) and the built CLI.
std::filesystem::path SourceDir();
std::filesystem::path CliPath();

}  // namespace sixdof::testing

/// Skip the current test with a clear message when a reference file is missing (fail when
/// SIXDOF_REQUIRE_REFERENCE_DATA=1, as in CI).
#define SIXDOF_REQUIRE_REFERENCE(path_var, relative)                                     \
  const std::filesystem::path path_var = ::sixdof::testing::FindReference(relative);     \
  if (path_var.empty()) {                                                                \
    if (::sixdof::testing::Required("SIXDOF_REQUIRE_REFERENCE_DATA")) {                  \
      FAIL() << "reference data '" << (relative) << "' not found under "                 \
             << ::sixdof::testing::ReferenceDir() << " and SIXDOF_REQUIRE_REFERENCE_DATA=1"; \
    }                                                                                    \
    GTEST_SKIP() << "reference data '" << (relative) << "' not found under "             \
                 << ::sixdof::testing::ReferenceDir()                                    \
                 << " (set SIXDOF_REFERENCE_DIR to the shared/ folder)";                 \
  }

/// Skip the current test when gnuplot is not installed (fail when SIXDOF_REQUIRE_GNUPLOT=1).
#define SIXDOF_REQUIRE_GNUPLOT()                                                          \
  if (!::sixdof::testing::GnuplotAvailable()) {                                          \
    if (::sixdof::testing::Required("SIXDOF_REQUIRE_GNUPLOT")) {                         \
      FAIL() << "gnuplot is not installed and SIXDOF_REQUIRE_GNUPLOT=1";                 \
    }                                                                                    \
    GTEST_SKIP() << "gnuplot not installed (apt-get install gnuplot-nox)";               \
  }
