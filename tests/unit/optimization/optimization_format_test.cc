// problems/optimize/FORMAT.md's key tables are those the optimization registry generates.

#include <gtest/gtest.h>

#include "sixdof/optimization/optimization_schema.h"
#include "support/format_page_check.h"

namespace sixdof {
namespace {

TEST(FormatPage, OptimizationFile) {
  EXPECT_TRUE(testing::FormatPageMatches("problems/optimize/FORMAT.md", OptimizationSchema()));
}

}  // namespace
}  // namespace sixdof
