#include "sixdof/study/distributor.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "study/distributor_internal.h"

namespace sixdof {
namespace detail {

BlockFeed::BlockFeed(std::size_t count, std::size_t block)
    : generating_(true), count_(count), block_(block) {}

std::optional<Range> BlockFeed::Next() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return generating_ || closed_ || !queue_.empty(); });
  if (!queue_.empty()) {
    const Range range = queue_.front();
    queue_.pop_front();
    return range;
  }
  if (closed_ || next_ >= count_) return std::nullopt;
  const Range range{next_, next_ + std::min(block_, count_ - next_)};
  next_ = range.end;
  return range;
}

bool BlockFeed::Push(Range range) {
  {
    const std::lock_guard lock(mutex_);
    if (closed_) return false;
    queue_.push_back(range);
  }
  changed_.notify_one();
  return true;
}

void BlockFeed::Close() {
  {
    const std::lock_guard lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

bool BlockFeed::closed() const {
  const std::lock_guard lock(mutex_);
  return closed_;
}

std::string What(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
  }
  return "unknown exception";
}

Failure MakeFailure(std::size_t index, std::exception_ptr error, int rank) {
  const std::string what = What(error);
  std::string message = "sample " + std::to_string(index) + " failed";
  if (rank >= 0) message += " on rank " + std::to_string(rank);
  return Failure{index, std::move(error), message + ": " + what};
}

void Inbox::Add(std::size_t index, std::string result) {
  {
    const std::lock_guard lock(mutex_);
    pending_.results.emplace_back(index, std::move(result));
  }
  if (wake_on_results_) changed_.notify_one();
}

void Inbox::AddFailure(Failure failure) {
  {
    const std::lock_guard lock(mutex_);
    pending_.failures.push_back(std::move(failure));
  }
  changed_.notify_one();
}

void Inbox::AddBlockDone() {
  {
    const std::lock_guard lock(mutex_);
    ++pending_.blocks_done;
  }
  changed_.notify_one();
}

void Inbox::ProducerDone() {
  {
    const std::lock_guard lock(mutex_);
    --producers_;
  }
  changed_.notify_one();
}

bool Inbox::Take(Batch& out, std::chrono::microseconds timeout) {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] {
    return producers_ <= 0 || (wake_on_results_ && !pending_.results.empty()) ||
           !pending_.failures.empty() || pending_.blocks_done > 0;
  });
  out = std::move(pending_);
  pending_ = Batch{};
  return producers_ > 0;
}

WorkerPool::WorkerPool(int threads, const std::vector<std::size_t>& indices,
                       const SampleCompute& compute, BlockFeed& feed, Inbox& inbox, int rank)
    : feed_(feed) {
  const auto work = [&indices, &compute, &feed, &inbox, rank] {
    while (const std::optional<Range> range = feed.Next()) {
      for (std::size_t position = range->begin; position < range->end; ++position) {
        const std::size_t index = indices[position];
        try {
          inbox.Add(index, compute(index));
        } catch (...) {
          inbox.AddFailure(MakeFailure(index, std::current_exception(), rank));
          feed.Close();
        }
      }
      inbox.AddBlockDone();
    }
    inbox.ProducerDone();
  };
  threads_.reserve(static_cast<std::size_t>(threads));
  for (int k = 0; k < threads; ++k) {
    try {
      threads_.emplace_back(work);
    } catch (...) {  // no thread: the started ones stop, the inbox ends, the error propagates
      feed.Close();
      for (; k < threads; ++k) inbox.ProducerDone();
      throw;
    }
  }
}

void RunControl::Add(Failure failure) {
  if (!lowest || failure.index < lowest->index) lowest = std::move(failure);
}

bool RunControl::PollStop(const StopRequested& stop) {
  if (stopped || !stop) return stopped;
  try {
    stopped = stop();
  } catch (...) {
    if (!callback) callback = std::current_exception();
    stopped = true;
  }
  return stopped;
}

void RunControl::Rethrow() const {
  if (callback) std::rethrow_exception(callback);
  if (!lowest) return;
  if (lowest->error) std::rethrow_exception(lowest->error);
  throw std::runtime_error(lowest->message);
}

std::size_t DrainOnCoordinator(Inbox& inbox, BlockFeed& feed, const SampleDone& done,
                               const StopRequested& stop, RunControl& control,
                               const std::function<void()>& step) {
  using std::chrono::microseconds;
  const microseconds timeout = step ? microseconds(500) : microseconds(5000);
  std::size_t delivered = 0;
  for (bool more = true; more;) {
    if (step) step();
    Batch batch;
    more = inbox.Take(batch, timeout);
    for (auto& [index, result] : batch.results) {
      if (control.callback) break;  // done() failed: the remaining results are dropped
      try {
        done(index, std::move(result));
        ++delivered;
      } catch (...) {
        control.callback = std::current_exception();
        feed.Close();
      }
    }
    for (Failure& failure : batch.failures) {
      control.Add(std::move(failure));
      feed.Close();
    }
    if (control.PollStop(stop)) feed.Close();
  }
  return delivered;
}

void CheckArguments(std::size_t block, int threads) {
  if (block == 0) throw std::invalid_argument("Distributor::Run: block must be >= 1");
  if (threads < 1) throw std::invalid_argument("Distributor: threads must be >= 1");
}

}  // namespace detail

namespace {

/// Threads of this process: `threads` computing threads pull blocks from a generating feed and
/// the calling thread drains their results into done().
class LocalDistributor final : public Distributor {
 public:
  explicit LocalDistributor(int threads) : threads_(threads) { detail::CheckArguments(1, threads); }
  bool is_coordinator() const override { return true; }
  int rank() const override { return 0; }
  int ranks() const override { return 1; }
  int threads_per_rank() const override { return threads_; }
  std::string Broadcast(std::string text) override { return text; }
  int BroadcastInt(int value) override { return value; }

  std::size_t Run(const std::vector<std::size_t>& indices, std::size_t block,
                  const SampleCompute& compute, const SampleDone& done,
                  const StopRequested& stop) override {
    detail::CheckArguments(block, threads_);
    detail::RunControl control;
    detail::BlockFeed feed(indices.size(), block);
    if (control.PollStop(stop)) feed.Close();
    detail::Inbox inbox(threads_);
    std::size_t delivered = 0;
    {
      const detail::WorkerPool pool(threads_, indices, compute, feed, inbox, -1);
      delivered = detail::DrainOnCoordinator(inbox, feed, done, stop, control, {});
    }  // joins the pool (its threads have all ended)
    control.Rethrow();
    return delivered;
  }

 private:
  int threads_;
};

}  // namespace

namespace detail {

bool LaunchedByMpiLauncher() {
  bool launched = false;
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    launched = launched || std::getenv(v) != nullptr;
  return launched;
}

}  // namespace detail

std::unique_ptr<Distributor> MakeLocalDistributor(int threads) {
  return std::make_unique<LocalDistributor>(threads);
}

std::unique_ptr<Distributor> MakeDistributor(int threads) {
  detail::CheckArguments(1, threads);
#if SIXDOF_WITH_MPI
  if (std::unique_ptr<Distributor> mpi = detail::MakeMpiDistributor(threads)) return mpi;
#endif
  return MakeLocalDistributor(threads);
}

bool BuiltWithMpi() {
#if SIXDOF_WITH_MPI
  return true;
#else
  return false;
#endif
}

void FinalizeDistributor() {
#if SIXDOF_WITH_MPI
  detail::FinalizeMpi();
#endif
}

}  // namespace sixdof
