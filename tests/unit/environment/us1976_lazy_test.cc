// Start-up guard (issue #16, item 1): no atmosphere work before main, and the diffusion model
// above 86 km is integrated only by the first call that needs it.
//
// The check runs in a fresh process: a "threadsafe" death test re-executes this test binary
// with only this test selected, so the child has run every static initializer of the library
// (and of the whole test binary) and nothing else.

#include <gtest/gtest.h>

#include <cstdlib>

#include "sixdof/core/scalar.h"
#include "sixdof/environment/us1976.h"
#include "environment/us1976_upper.h"

namespace sixdof {
namespace {

[[noreturn]] void CheckLazyUpperAtmosphere() {
  int code = 0;
  if (us1976::UpperTablesBuilt()) code |= 1;        // built during static initialization
  static_cast<void>(CalcUs1976(50000.0));
  static_cast<void>(CalcUs1976(Jet(86000.0, 0)));   // the top of the 7-layer model
  if (us1976::UpperTablesBuilt()) code |= 2;        // built by a call below 86 km
  static_cast<void>(CalcUs1976(120000.0));
  if (!us1976::UpperTablesBuilt()) code |= 4;       // not built when needed
  std::exit(code);
}

TEST(Us1976LazyTest, UpperAtmosphereIsBuiltOnFirstUseAbove86Km) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(CheckLazyUpperAtmosphere(), ::testing::ExitedWithCode(0), "")
      << "exit code bits: 1 built before main, 2 built below 86 km, 4 not built above";
}

}  // namespace
}  // namespace sixdof
