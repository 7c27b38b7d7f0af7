// The right-hand side allocates nothing (issue #16, item 2): every global operator new of this
// test binary is counted while a test switches counting on.

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "rhs_test_models.h"
#include "sixdof/core/scalar.h"
#include "sixdof/dynamics/dynamics.h"

namespace {
thread_local bool g_counting = false;
thread_local long g_allocations = 0;
}  // namespace

// Every unaligned form is replaced, so that whatever new allocates its delete frees: a partial
// replacement (the nothrow new of std::stable_sort's buffer left to the runtime, its delete
// here) is an alloc-dealloc mismatch under AddressSanitizer. The aligned forms stay the
// runtime's, new and delete alike.
namespace {
void* CountedAllocation(std::size_t size) noexcept {
  if (g_counting) ++g_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
}  // namespace

void* operator new(std::size_t size) {
  if (void* p = CountedAllocation(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* p = CountedAllocation(size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return CountedAllocation(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return CountedAllocation(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace sixdof {
namespace {

template <typename T>
long AllocationsPerEvaluation(const Scenario<T>& s) {
  StateVector<T> y = s.initial_state;
  if constexpr (!std::is_same_v<T, double>) {
    for (int k = 0; k < kJetSize; ++k) y(3 + k).v[k] = 1.0;
  }
  static_cast<void>(CalcTimeDerivatives(s.model, T(0.5), y));  // first use outside the count
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 10; ++i) {
    const StateVector<T> ydot = CalcTimeDerivatives(s.model, T(0.5 + 0.01 * i), y);
    y(0) += T(1e-9) * ydot(0);
  }
  g_counting = false;
  return g_allocations;
}

TEST(RhsAllocationTest, CountingAllocatorSeesAllocations) {
  g_allocations = 0;
  g_counting = true;
  std::vector<double>* v = new std::vector<double>(3);
  g_counting = false;
  delete v;
  EXPECT_EQ(g_allocations, 2);  // the vector and its storage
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
