// Inputs the fuzz campaign (tests/fuzz, README "Fuzzing and sanitizers") found to crash, kept
// as regression tests: each must be an InputError (a message, exit 2), nothing else.

#include <gtest/gtest.h>

#include <string>

#include "sixdof/core/error.h"
#include "sixdof/optimization/load_optimization.h"

namespace sixdof::testing {
namespace {

TEST(FuzzFindings, AProblemReferenceOfTheWrongTypeIsAnInputError) {
  // optimization_fuzz, crash-df2a3517: `problem = 100.0` left an empty reference, and
  // std::filesystem::absolute("") threw filesystem_error out of the loader (a file read from
  // the current folder: the referring file had no folder part).
  const std::string text =
      "[optimization]\nname = \"finner_range\"\nproblem  = 100.0\n\n[[objective]]\nupper = 1.0\n";
  try {
    (void)ParseOptimization(text, "optimize.toml", {}, "");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("optimize.toml:3: optimization.problem = 100.0: expected a problem file"),
              std::string::npos)
        << message;
    EXPECT_EQ(message.find("directory"), std::string::npos) << message;  // the folder is not read
  }
}

}  // namespace
}  // namespace sixdof::testing
