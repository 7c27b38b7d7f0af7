// The local work distributor (include/sixdof/study/distributor.h): every index exactly once
// with the right result, done() on the calling thread only, stop() and exceptions honoured,
// dynamic hand-out (a long sample does not stall the others). The MPI distributor is checked by
// tests/mpi/distributor_mpi_check.cc under mpirun.

#include "sixdof/study/distributor.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <thread>
#include <tuple>

namespace sixdof {
namespace {

using namespace std::chrono_literals;

std::string Compute(std::size_t index) { return "r" + std::to_string(index * index); }

/// Non-contiguous indices: 5, 8, 11, ...
std::vector<std::size_t> Strided(std::size_t count) {
  std::vector<std::size_t> indices(count);
  for (std::size_t k = 0; k < count; ++k) indices[k] = 5 + 3 * k;
  return indices;
}

struct SampleError {
  std::size_t index;
};

class DistributorGrid : public ::testing::TestWithParam<std::tuple<int, std::size_t, std::size_t>> {
};

TEST_P(DistributorGrid, EveryIndexExactlyOnceOnTheCallingThread) {
  const auto [threads, block, count] = GetParam();
  const std::unique_ptr<Distributor> distributor = MakeLocalDistributor(threads);
  const std::vector<std::size_t> indices = Strided(count);
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> computed_on_caller{0};
  std::map<std::size_t, std::string> seen;
  int duplicates = 0;
  int done_elsewhere = 0;
  const std::size_t delivered = distributor->Run(
      indices, block,
      [&](std::size_t i) {
        if (std::this_thread::get_id() == caller) ++computed_on_caller;
        return Compute(i);
      },
      [&](std::size_t i, std::string result) {
        if (std::this_thread::get_id() != caller) ++done_elsewhere;
        if (!seen.emplace(i, std::move(result)).second) ++duplicates;
      },
      [] { return false; });
  EXPECT_EQ(delivered, count);
  EXPECT_EQ(duplicates, 0);
  EXPECT_EQ(done_elsewhere, 0);
  EXPECT_EQ(computed_on_caller.load(), 0);  // the calling thread only drains
  ASSERT_EQ(seen.size(), count);
  for (std::size_t i : indices) EXPECT_EQ(seen.at(i), Compute(i)) << i;
}

INSTANTIATE_TEST_SUITE_P(Local, DistributorGrid,
                         ::testing::Combine(::testing::Values(1, 2, 4),
                                            ::testing::Values<std::size_t>(1, 7, 1000),
                                            ::testing::Values<std::size_t>(0, 1, 20, 999, 1001)));

TEST(Distributor, LocalDescribesItself) {
  const std::unique_ptr<Distributor> distributor = MakeLocalDistributor(3);
  EXPECT_TRUE(distributor->is_coordinator());
  EXPECT_EQ(distributor->rank(), 0);
  EXPECT_EQ(distributor->ranks(), 1);
  EXPECT_EQ(distributor->threads_per_rank(), 3);
  EXPECT_EQ(distributor->Broadcast("text"), "text");
  EXPECT_EQ(distributor->BroadcastInt(7), 7);
}

TEST(Distributor, WithoutALauncherMakeDistributorIsLocal) {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) GTEST_SKIP() << "running under an MPI launcher (" << v << ")";
  const std::unique_ptr<Distributor> distributor = MakeDistributor(2);
  EXPECT_TRUE(distributor->is_coordinator());
  EXPECT_EQ(distributor->ranks(), 1);
  EXPECT_EQ(distributor->threads_per_rank(), 2);
  FinalizeDistributor();  // a no-op: MPI was not initialized
  FinalizeDistributor();
}

TEST(Distributor, RejectsBadArguments) {
  EXPECT_THROW(MakeLocalDistributor(0), std::invalid_argument);
  EXPECT_THROW(MakeDistributor(-1), std::invalid_argument);
  const std::unique_ptr<Distributor> distributor = MakeLocalDistributor(1);
  EXPECT_THROW(distributor->Run(Strided(3), 0, Compute, [](std::size_t, std::string) {}, {}),
               std::invalid_argument);
}

TEST(Distributor, AnEmptyStopFunctionNeverStops) {
  const std::unique_ptr<Distributor> distributor = MakeLocalDistributor(2);
  std::size_t calls = 0;
  EXPECT_EQ(
      distributor->Run(Strided(50), 4, Compute, [&](std::size_t, std::string) { ++calls; }, {}),
      50u);
  EXPECT_EQ(calls, 50u);
}

TEST(Distributor, StopBeforeTheStartComputesNothing) {
  const std::unique_ptr<Distributor> distributor = MakeLocalDistributor(2);
  std::atomic<int> computed{0};
  const std::size_t delivered = distributor->Run(
      Strided(100), 3,
      [&](std::size_t i) {
        ++computed;
        return Compute(i);
      },
      [](std::size_t, std::string) { ADD_FAILURE() << "done() after a stop"; },
      [] { return true; });
  EXPECT_EQ(delivered, 0u);
  EXPECT_EQ(computed.load(), 0);
}

TEST(Distributor, StopHandsOutNoNewBlockAndFinishesTheRunningOnes) {
  for (int threads : {1, 2, 4}) {
    const std::unique_ptr<Distributor> distributor = MakeLocalDistributor(threads);
    std::size_t calls = 0;
    std::map<std::size_t, int> per_block;  // block number -> results
    const std::size_t delivered = distributor->Run(
        Strided(2000), 5,
        [](std::size_t i) {
          std::this_thread::sleep_for(200us);
          return Compute(i);
        },
        [&](std::size_t i, std::string) {
          ++calls;
          ++per_block[(i - 5) / 3 / 5];
        },
        [&] { return calls >= 30; });
    EXPECT_EQ(delivered, calls);
    EXPECT_GE(delivered, 30u);
    EXPECT_LT(delivered, 1500u) << threads << " threads";  // of 2000 (about 50 unless loaded)
    for (const auto& [b, n] : per_block) EXPECT_EQ(n, 5) << "block " << b << " not finished";
  }
}

TEST(Distributor, StopIsPolledWhileALongSampleRuns) {
  const std::unique_ptr<Distributor> distributor = MakeLocalDistributor(1);
  const auto start = std::chrono::steady_clock::now();
  std::size_t calls = 0;
  const std::size_t delivered = distributor->Run(
      Strided(1000), 1,
      [](std::size_t i) {
        if (i == 5) std::this_thread::sleep_for(300ms);
        return Compute(i);
      },
      [&](std::size_t, std::string) { ++calls; },
      [&] { return std::chrono::steady_clock::now() - start > 50ms; });
  EXPECT_EQ(delivered, calls);
  EXPECT_LE(delivered, 3u);  // the long first sample, and at most the block taken meanwhile
}

TEST(Distributor, ALongSampleDoesNotStallTheOthers) {
  const std::unique_ptr<Distributor> distributor = MakeLocalDistributor(2);
  std::vector<std::size_t> order;
  distributor->Run(
      Strided(100), 1,
      [](std::size_t i) {
        std::this_thread::sleep_for(i == 5 ? 500ms : 100us);
        return Compute(i);
      },
      [&](std::size_t i, std::string) { order.push_back(i); }, {});
  ASSERT_EQ(order.size(), 100u);
  EXPECT_EQ(order.back(), 5u);  // the other thread did the 99 others meanwhile
}

TEST(Distributor, ThreadsRunInParallel) {
  const std::unique_ptr<Distributor> distributor = MakeLocalDistributor(4);
  const auto start = std::chrono::steady_clock::now();
  distributor->Run(
      Strided(16), 1,
      [](std::size_t i) {
        std::this_thread::sleep_for(25ms);
        return Compute(i);
      },
      [](std::size_t, std::string) {}, {});
  EXPECT_LT(std::chrono::steady_clock::now() - start, 300ms);  // 400 ms serially, 100 ms ideal
}

TEST(Distributor, RethrowsTheLowestFailingIndexAfterTheRunningBlocks) {
  for (int threads : {1, 2, 4}) {
    const std::unique_ptr<Distributor> distributor = MakeLocalDistributor(threads);
    std::size_t calls = 0;
    try {
      distributor->Run(
          Strided(3000), 10,
          [](std::size_t i) {
            if (i == 11 || i == 8) throw SampleError{i};  // both in the first block
            std::this_thread::sleep_for(100us);           // (all threads start meanwhile)
            return Compute(i);
          },
          [&](std::size_t, std::string) { ++calls; }, {});
      ADD_FAILURE() << "no exception";
    } catch (const SampleError& e) {
      EXPECT_EQ(e.index, 8u);
    }
    EXPECT_GE(calls, 8u);  // the rest of the failing block was delivered
    EXPECT_LT(calls, 2000u) << threads << " threads: no new block after a failure";
  }
}

TEST(Distributor, RethrowsAnExceptionOfDone) {
  const std::unique_ptr<Distributor> distributor = MakeLocalDistributor(2);
  std::size_t calls = 0;
  EXPECT_THROW(distributor->Run(Strided(5000), 3, Compute,
                                [&](std::size_t, std::string) {
                                  if (++calls == 4) throw std::logic_error("done failed");
                                },
                                {}),
               std::logic_error);
  EXPECT_EQ(calls, 4u);  // no done() after it threw
}

TEST(Distributor, RethrowsAnExceptionOfStop) {
  const std::unique_ptr<Distributor> distributor = MakeLocalDistributor(2);
  EXPECT_THROW(distributor->Run(
                   Strided(100), 3, Compute, [](std::size_t, std::string) {},
                   []() -> bool { throw std::domain_error("stop failed"); }),
               std::domain_error);
}

TEST(Distributor, CanRunTwice) {
  const std::unique_ptr<Distributor> distributor = MakeLocalDistributor(2);
  for (int run = 0; run < 2; ++run) {
    std::size_t sum = 0;
    EXPECT_EQ(distributor->Run(Strided(10), 3, Compute,
                               [&](std::size_t i, std::string) { sum += i; }, {}),
              10u);
    EXPECT_EQ(sum, 10u * 5 + 3u * 45);
  }
}

}  // namespace
}  // namespace sixdof
