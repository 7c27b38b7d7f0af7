// The standard normal CDF and quantile (sixdof/montecarlo/normal.h).
// Reference values: mpmath 1.3.0 at 40 significant digits (scipy is not installed here):
// mp.ncdf(z), and the quantile by bisection on ln(mp.ncdf(z)) - ln(p) (200 halvings).

#include "sixdof/montecarlo/normal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sixdof {
namespace {

struct Pair {
  double x;
  double ref;
};

TEST(MonteCarloNormal, QuantileMatchesHighPrecisionReference) {
  const Pair cases[] = {
      {1e-300, -37.047096299361199237}, {1e-100, -21.273453560965324294},
      {1e-20, -9.2623400897984075796},  {1e-10, -6.3613409024040561991},
      {1e-5, -4.2648907939228246102},   {0.001, -3.0902323061678135354},
      {0.01, -2.3263478740408410931},   {0.025, -1.9599639845400542118},
      {0.1, -1.2815515655446004353},    {0.3, -0.52440051270804081597},
  };
  for (const Pair& c : cases) {
    // AS 241 is accurate to ~1e-16 relative; 2e-15 allows a few ulps of rounding in the
    // rational function and the log/sqrt of the tail branch (observed max 3.1e-16).
    EXPECT_NEAR(NormalQuantile(c.x), c.ref, 2e-15 * std::fabs(c.ref)) << "p = " << c.x;
  }
  EXPECT_EQ(NormalQuantile(0.5), 0.0);
  // The double 0.975 is off by ~2e-17, i.e. 4e-16 in z (1 / phi(1.96) = 17): within 2e-15.
  EXPECT_NEAR(NormalQuantile(0.975), 1.9599639845400542118, 2e-15 * 1.96);
}

TEST(MonteCarloNormal, QuantileEdgeValues) {
  EXPECT_EQ(NormalQuantile(0.0), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(NormalQuantile(1.0), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(NormalQuantile(-0.1)));
  EXPECT_TRUE(std::isnan(NormalQuantile(1.5)));
  EXPECT_TRUE(std::isnan(NormalQuantile(std::numeric_limits<double>::quiet_NaN())));
  // Dyadic p: 1 - p is exact, so the symmetry must hold bit for bit (same branch, negated).
  for (double p : {0.5 - 0.0625, 0.25, 0.125, 1.0 / 1024.0, std::ldexp(1.0, -40)}) {
    EXPECT_EQ(NormalQuantile(1.0 - p), -NormalQuantile(p)) << p;
  }
}

TEST(MonteCarloNormal, CdfMatchesHighPrecisionReference) {
  const Pair cases[] = {
      {-37, 5.7255712225245768227e-300}, {-30, 4.9067139271481870595e-198},
      {-20, 2.7536241186062336951e-89},  {-10, 7.619853024160526066e-24},
      {-8, 6.2209605742717841235e-16},   {-5, 2.8665157187919391167e-7},
      {-2, 0.0227501319481792072},       {-1, 0.15865525393145705141},
      {-0.5, 0.30853753872598689636},    {0.5, 0.69146246127401310364},
      {1, 0.84134474606854294859},       {2, 0.9772498680518207928},
      {5, 0.99999971334842812081},       {8, 0.9999999999999993779},
  };
  for (const Pair& c : cases) {
    // Cody's approximations reach ~1e-16 relative and the split exp(-z^2/2) keeps that in
    // the tail; 2e-15 relative allows the final products (observed max 4.4e-16 on a grid).
    EXPECT_NEAR(NormalCdf(c.x), c.ref, 2e-15 * c.ref) << "z = " << c.x;
  }
  EXPECT_EQ(NormalCdf(0.0), 0.5);
  EXPECT_EQ(NormalCdf(-std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_EQ(NormalCdf(std::numeric_limits<double>::infinity()), 1.0);
  EXPECT_EQ(NormalCdf(-40.0), 0.0);  // below the smallest subnormal
  EXPECT_TRUE(std::isnan(NormalCdf(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_NEAR(NormalPdf(1.0), 0.24197072451914334980, 1e-16);  // exp(-1/2) / sqrt(2 pi)
}

TEST(MonteCarloNormal, QuantileInvertsCdfOverMinus8To8) {
  for (double z = -8.0; z <= 8.0; z += 1.0 / 64.0) {
    const double back = NormalQuantile(NormalCdf(z));
    if (z <= 0.0) {
      // Lower half: Phi(z) is held to ~1e-16 relative, and dz = dPhi / phi(z) = (rel err)
      // Phi / phi <= (rel err) max(1, 1/|z|)-ish, so 1e-14 absolute (relative for |z| > 1)
      // is a safe bound for the round trip.
      EXPECT_NEAR(back, z, 1e-14 * std::max(1.0, std::fabs(z))) << z;
    } else {
      // Upper half: Phi(z) near 1 is only resolved to the double spacing 2^-53 of [0.5, 1),
      // so z is recoverable to 2^-53 / phi(z) at best (about 0.02 at z = 8) -- the limit of
      // the representation, not of the functions; use 1 - Phi(z) = Phi(-z) for the tail.
      const double limit = 1.2e-16 / NormalPdf(z) + 1e-14 * z;
      EXPECT_NEAR(back, z, limit) << z;
    }
  }
}

}  // namespace
}  // namespace sixdof
