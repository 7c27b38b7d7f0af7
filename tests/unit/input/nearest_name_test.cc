// The "did you mean" of unknown names: typos and truncations found, others not, and a long
// unknown name (the measurement fuzzer's 8 kB header cell took 55 ms) costs no distance
// matrix: the candidates that differ from it in length by more than the accepted distance
// are skipped.

#include "sixdof/input/nearest_name.h"

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "unit/support/counting_allocator.h"

namespace sixdof {
namespace {

const std::vector<std::string_view> kCandidates = {"mass_kg", "model", "latitude_deg",
                                                   "longitude_deg", "altitude_m"};

TEST(NearestNameTest, TyposAndTruncationsAreFoundOthersAreNot) {
  EXPECT_EQ(NearestName("modle", kCandidates), "model");
  EXPECT_EQ(NearestName("latitude_dg", kCandidates), "latitude_deg");
  EXPECT_EQ(NearestName("mass", kCandidates), "mass_kg");  // a truncation
  EXPECT_EQ(NearestName("altitude_m_above_the_launcher", kCandidates), "altitude_m");  // extended
  EXPECT_EQ(NearestName("speed_mps", kCandidates), std::nullopt);
  EXPECT_EQ(NearestName("model", {}), std::nullopt);
}

TEST(NearestNameTest, ALongNameCostsNoDistanceMatrix) {
  const std::string long_name(8000, 'x');
  std::optional<std::string_view> near = std::string_view("unset");
  EXPECT_EQ(testing::CountAllocations([&] { near = NearestName(long_name, kCandidates); }), 0);
  EXPECT_EQ(near, std::nullopt);
  const std::string extended = "mass_kg" + long_name;  // still a likely extension
  EXPECT_EQ(NearestName(extended, kCandidates), "mass_kg");
}

}  // namespace
}  // namespace sixdof
