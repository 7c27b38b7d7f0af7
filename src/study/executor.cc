#include "sixdof/study/executor.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <stdexcept>
#include <thread>

namespace sixdof {
namespace {

/// Runs the tasks, keeping the exception of the lowest index that threw.
class Batch {
 public:
  Batch(std::size_t count, const std::function<void(std::size_t)>& task)
      : task_(task), errors_(count) {}

  void RunIndex(std::size_t i) {
    try {
      task_(i);
    } catch (...) {
      errors_[i] = std::current_exception();
    }
  }
  void RethrowFirst() const {
    for (const std::exception_ptr& e : errors_)
      if (e) std::rethrow_exception(e);
  }

 private:
  const std::function<void(std::size_t)>& task_;
  std::vector<std::exception_ptr> errors_;  ///< one slot per task: no locking
};

}  // namespace

void SerialExecutor::Run(std::size_t count, const std::function<void(std::size_t)>& task) const {
  Batch batch(count, task);
  for (std::size_t i = 0; i < count; ++i) batch.RunIndex(i);
  batch.RethrowFirst();
}

ThreadExecutor::ThreadExecutor(int threads) : threads_(threads) {
  if (threads < 1) throw std::invalid_argument("ThreadExecutor: threads must be >= 1");
}

void ThreadExecutor::Run(std::size_t count, const std::function<void(std::size_t)>& task) const {
  Batch batch(count, task);
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) batch.RunIndex(i);
  };
  const std::size_t helpers =
      std::min<std::size_t>(static_cast<std::size_t>(threads_), count) - (count > 0 ? 1 : 0);
  std::vector<std::thread> pool;
  pool.reserve(helpers);
  for (std::size_t k = 0; k < helpers; ++k) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  batch.RethrowFirst();
}

std::unique_ptr<Executor> MakeExecutor(int threads) {
  if (threads <= 1) return std::make_unique<SerialExecutor>();
  return std::make_unique<ThreadExecutor>(threads);
}

}  // namespace sixdof
