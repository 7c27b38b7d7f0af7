// The counting allocator of the unit tests (counting_allocator.h): every global operator new
// of this test binary is counted while CountAllocations runs its function.

#include "unit/support/counting_allocator.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <vector>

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

namespace sixdof::testing {

long CountAllocations(const std::function<void()>& body) {
  g_allocations = 0;
  g_counting = true;
  body();
  g_counting = false;
  return g_allocations;
}

namespace {

TEST(CountingAllocatorTest, SeesAllocations) {
  std::vector<double>* v = nullptr;
  EXPECT_EQ(CountAllocations([&] { v = new std::vector<double>(3); }), 2);  // the vector, its storage
  delete v;
}

}  // namespace
}  // namespace sixdof::testing
