#pragma once
// The pieces shared by the local and the MPI distributor (src/study/distributor.cc,
// src/study/mpi_distributor.cc): the block feed the computing threads pull from, the inbox
// their results go to, the pool of computing threads and the coordinator's drain loop.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "sixdof/study/distributor.h"

namespace sixdof::detail {

/// Positions [begin, end) in the list of indices of a Run.
struct Range {
  std::size_t begin = 0;
  std::size_t end = 0;
};

/// Blocks for the computing threads: either generated (the blocks of [0, count), on the
/// coordinator) or pushed (the blocks a worker rank received). Close() ends the generation and
/// drops later pushes; blocks already queued are still served. Thread-safe.
class BlockFeed {
 public:
  /// A generating feed: the blocks of `block` positions of [0, count).
  BlockFeed(std::size_t count, std::size_t block);
  /// A pushed feed, empty until Push.
  BlockFeed() = default;
  /// The next block; waits while a pushed feed is empty and open. Empty when done.
  std::optional<Range> Next();
  /// Queues a block; false (dropped) once closed.
  bool Push(Range range);
  /// Hands out no new block.
  void Close();
  /// Whether Close() was called.
  bool closed() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Range> queue_;
  bool generating_ = false;
  bool closed_ = false;
  std::size_t next_ = 0;
  std::size_t count_ = 0;
  std::size_t block_ = 1;
};

/// A sample whose compute threw: the exception where it was thrown (null on another rank).
struct Failure {
  std::size_t index = 0;
  std::exception_ptr error;
  std::string message;
};
/// The failure of sample `index`; `rank` >= 0 names the rank in the message.
Failure MakeFailure(std::size_t index, std::exception_ptr error, int rank);
/// The what() of a std::exception, else "unknown exception".
std::string What(const std::exception_ptr& error);

/// What producers delivered since the last Inbox::Take.
struct Batch {
  std::vector<std::pair<std::size_t, std::string>> results;
  std::vector<Failure> failures;
  std::size_t blocks_done = 0;
};

/// Where producers (computing threads, the MPI service) put results for the draining thread.
class Inbox {
 public:
  /// `producers`: how many ProducerDone() calls end the inbox; without `wake_on_results`, Take
  /// wakes on failures, finished blocks and the end only.
  explicit Inbox(int producers, bool wake_on_results = true)
      : producers_(producers), wake_on_results_(wake_on_results) {}
  /// Adds a result.
  void Add(std::size_t index, std::string result);
  /// Adds a failure.
  void AddFailure(Failure failure);
  /// Counts a finished block.
  void AddBlockDone();
  /// One producer will add nothing more.
  void ProducerDone();
  /// Waits up to `timeout` for news and moves it to `out`; false once every producer is done
  /// (then `out` holds the last news).
  bool Take(Batch& out, std::chrono::microseconds timeout);

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  Batch pending_;
  int producers_;
  bool wake_on_results_;
};

/// `threads` threads computing the samples of the blocks of `feed` into `inbox` (each a
/// producer of it); a failing sample closes the feed. The destructor closes the feed (a no-op
/// after a normal end; on an error path, waiting threads end) and joins them.
class WorkerPool {
 public:
  /// Starts the threads; `rank` >= 0 is named in failure messages.
  WorkerPool(int threads, const std::vector<std::size_t>& indices, const SampleCompute& compute,
             BlockFeed& feed, Inbox& inbox, int rank);
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool() { feed_.Close(); }

 private:
  BlockFeed& feed_;
  std::vector<std::jthread> threads_;  // joined after the destructor's body
};

/// A Run's stop state and errors: the lowest failing index of compute and the first exception
/// of done() or stop() (rethrown first).
struct RunControl {
  bool stopped = false;
  std::optional<Failure> lowest;
  std::exception_ptr callback;
  /// Keeps `failure` if its index is the lowest so far.
  void Add(Failure failure);
  /// Polls stop() (once it said true, never again); an exception counts as a stop.
  bool PollStop(const StopRequested& stop);
  /// Rethrows the callback error, else the lowest failure, if any.
  void Rethrow() const;
};

/// The coordinator's side of a Run: passes the results of `inbox` to done() until every
/// producer is done, closing `feed` on stop or failure; calls `step` (if any) every iteration,
/// at most 0.5 ms apart. Returns the number of results delivered.
std::size_t DrainOnCoordinator(Inbox& inbox, BlockFeed& feed, const SampleDone& done,
                               const StopRequested& stop, RunControl& control,
                               const std::function<void()>& step);

/// Throws std::invalid_argument for block 0 or threads < 1.
void CheckArguments(std::size_t block, int threads);

/// Whether an MPI launcher (mpirun, srun, ...) started this process: its environment variables.
bool LaunchedByMpiLauncher();

#if SIXDOF_WITH_MPI
/// The MPI distributor, or null when the process was not launched by an MPI launcher or runs
/// alone (src/study/mpi_distributor.cc; the sixdof command's forwarder loads the module only
/// when launched, src/cli/lazy_backends.cc).
std::unique_ptr<Distributor> MakeMpiDistributor(int threads);
/// MPI_Finalize if MakeMpiDistributor called MPI_Init_thread; idempotent.
void FinalizeMpi();
#endif

}  // namespace sixdof::detail
