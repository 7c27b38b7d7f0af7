// problems/fit/README.md's key tables are those the fit registry generates.

#include <gtest/gtest.h>

#include "sixdof/identification/fit_schema.h"
#include "support/format_page_check.h"

namespace sixdof {
namespace {

TEST(FormatPage, FitFile) {
  EXPECT_TRUE(testing::FormatPageMatches("problems/fit/README.md", FitSchema()));
}

}  // namespace
}  // namespace sixdof
