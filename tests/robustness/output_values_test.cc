// Issue #15 item 10: eq 34's aero_roll_rate_radps printed -6.5e15 at a total angle of attack of
// ~1e-14 rad (0/0: the plane of the angle of attack is undefined there). It is NaN below
// 1e-8 rad (include/sixdof/simulation/output_row.h) and finite, of the size of the rates, once
// the vehicle has an angle of attack.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "support/csv_table.h"
#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

TEST(OutputValues, AeroRollRateIsNanWhereTheAngleOfAttackPlaneIsUndefined) {
  const std::filesystem::path out = FreshTempDir("aero_roll_rate");
  const CommandResult run =
      RunSixdof("run problems/demo/finner_coast.toml --quiet --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const CsvTable t = CsvTable::Read(out / "trajectory.csv");
  const std::vector<double> rate = t.Column("aero_roll_rate_radps");
  const std::vector<double> aoa = t.Column("total_aoa_deg");
  ASSERT_GT(rate.size(), 10u);
  EXPECT_LT(aoa[0], 1e-6);           // launched along its velocity: alpha_bar ~ 1e-14
  EXPECT_EQ(t.Text(0, "aero_roll_rate_radps"), "nan");  // was 35727000971509820
  for (std::size_t i = 1; i < rate.size(); ++i) {
    if (aoa[i] < 1e-3) continue;  // 1e-3 deg: well above the 1e-8 rad limit
    ASSERT_TRUE(std::isfinite(rate[i])) << "row " << i;
    EXPECT_LT(std::abs(rate[i]), 1e4) << "row " << i;  // rad/s: the size of the body rates
  }
}

}  // namespace
}  // namespace sixdof::testing
