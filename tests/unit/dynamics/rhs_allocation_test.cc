// The right-hand side allocates nothing (issue #16, item 2), counted by the unit tests'
// counting allocator.

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "rhs_test_models.h"
#include "unit/support/counting_allocator.h"
#include "sixdof/core/scalar.h"
#include "sixdof/dynamics/dynamics.h"

namespace sixdof {
namespace {

template <typename T>
long AllocationsPerEvaluation(const Scenario<T>& s) {
  StateVector<T> y = s.initial_state;
  if constexpr (!std::is_same_v<T, double>) {
    for (int k = 0; k < kJetSize; ++k) y(3 + k).v[k] = 1.0;
  }
  static_cast<void>(CalcTimeDerivatives(s.model, T(0.5), y));  // first use outside the count
  return testing::CountAllocations([&] {
    for (int i = 0; i < 10; ++i) {
      const StateVector<T> ydot = CalcTimeDerivatives(s.model, T(0.5 + 0.01 * i), y);
      y(0) += T(1e-9) * ydot(0);
    }
  });
}

TEST(RhsAllocationTest, TableModelAllocatesNothing) {
  EXPECT_EQ(AllocationsPerEvaluation(testing::TableModelWithWind<double>()), 0);
  EXPECT_EQ(AllocationsPerEvaluation(testing::TableModelWithWind<Jet>()), 0);
}

TEST(RhsAllocationTest, ConstantModelAllocatesNothing) {
  Scenario<double> s = testing::TableModelWithWind<double>();
  s.model.aero.kind = AeroKind::kConstant;
  s.model.aero.constant.reference_area_m2 = 0.01;
  s.model.aero.constant.drag_coefficient = 0.3;
  EXPECT_EQ(AllocationsPerEvaluation(s), 0);
}

}  // namespace
}  // namespace sixdof
