#pragma once
// Executors run a batch of independent tasks (one study point each) serially or on threads
// (and, with the Monte Carlo issue, on MPI ranks). A task writes only its own result slot and
// the caller reduces the slots in index order afterwards, so results do not depend on the
// executor, the thread count or the order in which tasks finish: bit for bit.

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

namespace sixdof {

class Executor {
 public:
  virtual ~Executor() = default;
  /// Runs task(i) for every i in [0, count) and returns when all are done. If tasks throw,
  /// the exception of the lowest index is rethrown after all tasks have finished.
  virtual void Run(std::size_t count, const std::function<void(std::size_t)>& task) const = 0;
  /// How many tasks may run at once.
  virtual int concurrency() const = 0;
};

/// In the calling thread, in index order.
class SerialExecutor final : public Executor {
 public:
  void Run(std::size_t count, const std::function<void(std::size_t)>& task) const override;
  int concurrency() const override { return 1; }
};

/// On `threads` threads (the calling one among them), each taking the next index.
class ThreadExecutor final : public Executor {
 public:
  explicit ThreadExecutor(int threads);
  void Run(std::size_t count, const std::function<void(std::size_t)>& task) const override;
  int concurrency() const override { return threads_; }

 private:
  int threads_;
};

/// A serial executor for threads <= 1, else a thread executor.
std::unique_ptr<Executor> MakeExecutor(int threads);

/// f(i) for every i, results in index order.
template <typename R, typename F>
std::vector<R> MapIndexed(const Executor& executor, std::size_t count, F&& f) {
  std::vector<R> results(count);
  executor.Run(count, [&](std::size_t i) { results[i] = f(i); });
  return results;
}

}  // namespace sixdof
