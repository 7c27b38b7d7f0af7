#pragma once
// Counts the global operator new calls of this test binary (the unit tests) while a function
// runs: the right-hand side allocates nothing (issue #16 item 2), a long unknown name costs
// no distance matrix. The replacement operators are in counting_allocator_test.cc.

#include <functional>

namespace sixdof::testing {

/// The allocations made on this thread by `body`.
long CountAllocations(const std::function<void()>& body);

}  // namespace sixdof::testing
