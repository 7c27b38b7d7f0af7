// The MPI distributor (compiled to nothing without SIXDOF_WITH_MPI). Rank 0 computes like the
// local distributor, from the generating feed, while a service thread answers the other ranks
// (src/study/mpi_exchange.h): each request of a worker rank carries the results (and failures)
// it finished since its last message and gets one block. A worker rank keeps threads + 1 blocks
// in hand or requested, so that its threads never wait for a reply; when it gets no more blocks
// it sends a final message. Run ends with a broadcast of the outcome (results delivered, error)
// so that every rank returns or throws alike.
// MPI thread level: only one thread calls MPI at a time (MPI_THREAD_SERIALIZED): the service
// thread during Run on rank 0, else the thread calling Run / Broadcast. With a lower level, rank
// 0 serves on the calling thread between results instead (FUNNELED: call from the main thread).
#if SIXDOF_WITH_MPI

#include <cstdio>
#include <cstdlib>

#include "study/mpi_exchange.h"

namespace sixdof::detail {
namespace {

using namespace mpi;

// Debian's sequential MUMPS (libdmumps_seq, linked through Ipopt) exports stubs named
// MPI_Init, MPI_Comm_rank, MPI_Finalize and MPI_Wtime that shadow OpenMPI's in the executable
// (its stub MPI_Comm_rank answers rank 0 on every rank; its MPI_Finalize does nothing). Of
// those this file needs MPI_Comm_rank and MPI_Finalize: it calls their profiling-interface
// names PMPI_Comm_rank and PMPI_Finalize, which only OpenMPI defines (the MPI standard's
// name-shifted entry points). MPI_Init_thread, not MPI_Init, starts MPI. Ipopt's own calls
// keep the stubs, as before.
[[maybe_unused]] constexpr const char* kSequentialMumpsStubs = "MPI_Init MPI_Comm_rank MPI_Finalize MPI_Wtime";

struct Runtime {
  bool ready = false;
  bool owned = false;  // MPI_Init_thread called here, so MPI_Finalize too
  bool finalized = false;
  bool serialized = false;
  MPI_Comm comm = MPI_COMM_NULL;
  int rank = 0;
  int size = 1;
};
Runtime runtime;
std::mutex runtime_mutex;

class MpiDistributor final : public Distributor {
 public:
  explicit MpiDistributor(int threads) : threads_(threads) {}
  bool is_coordinator() const override { return runtime.rank == 0; }
  int rank() const override { return runtime.rank; }
  int ranks() const override { return runtime.size; }
  int threads_per_rank() const override { return threads_; }

  std::string Broadcast(std::string text) override {
    std::uint64_t size = text.size();
    BroadcastPolling(&size, 1, MPI_UINT64_T, runtime.comm);
    text.resize(size);
    BroadcastPolling(text.data(), CheckedCount(size), MPI_BYTE, runtime.comm);
    return text;
  }
  int BroadcastInt(int value) override {
    BroadcastPolling(&value, 1, MPI_INT, runtime.comm);
    return value;
  }

  std::size_t Run(const std::vector<std::size_t>& indices, std::size_t block,
                  const SampleCompute& compute, const SampleDone& done,
                  const StopRequested& stop) override {
    CheckArguments(block, threads_);
    RunControl control;
    std::size_t delivered = 0;
    try {  // the errors of compute, done() and stop() are in `control`: anything else is fatal
      if (is_coordinator())
        delivered = Coordinate(indices, block, compute, done, stop, control);
      else
        Work(indices, compute, control);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sixdof: MPI distributor on rank %d: %s\n", runtime.rank, e.what());
      MPI_Abort(MPI_COMM_WORLD, 3);  // rather than leave the other ranks waiting
    }
    // The outcome on every rank: kOk, kFailure (the lowest failing sample) or kCallback.
    enum : std::uint64_t { kOk, kFailure, kCallback };
    std::string outcome;
    if (is_coordinator()) {
      PutU64(outcome, delivered);
      PutU64(outcome, control.callback ? kCallback : control.lowest ? kFailure : kOk);
      PutU64(outcome, control.lowest ? control.lowest->index : 0);
      PutBytes(outcome, control.callback ? What(control.callback)
                        : control.lowest ? control.lowest->message
                                         : std::string());
    }
    outcome = Broadcast(std::move(outcome));
    Reader in(outcome);
    delivered = in.U64();
    const std::uint64_t kind = in.U64(), index = in.U64();
    const std::string message = in.Bytes();
    if (kind == kCallback && is_coordinator()) control.Rethrow();
    if (kind == kCallback)
      throw std::runtime_error("the coordinator's done() or stop() failed: " + message);
    if (kind == kFailure && control.lowest && control.lowest->index == index) control.Rethrow();
    if (kind == kFailure) throw std::runtime_error(message);
    return delivered;
  }

 private:
  std::size_t Coordinate(const std::vector<std::size_t>& indices, std::size_t block,
                         const SampleCompute& compute, const SampleDone& done,
                         const StopRequested& stop, RunControl& control) {
    BlockFeed feed(indices.size(), block);
    if (control.PollStop(stop)) feed.Close();
    Inbox inbox(threads_ + 1);  // the computing threads and the service
    Service service(runtime.comm, runtime.size, feed, inbox);
    const WorkerPool pool(threads_, indices, compute, feed, inbox, 0);
    if (!runtime.serialized)
      return DrainOnCoordinator(inbox, feed, done, stop, control, [&] { service.Poll(); });
    const std::jthread serving([&] { service.Loop(); });
    return DrainOnCoordinator(inbox, feed, done, stop, control, {});
  }

  void Work(const std::vector<std::size_t>& indices, const SampleCompute& compute,
            RunControl& control) {
    BlockFeed feed;
    Inbox inbox(threads_, false);  // woken by finished blocks, not by every result
    Uplink uplink(runtime.comm);
    std::vector<std::pair<std::size_t, std::string>> results;
    std::vector<Failure> failures;
    {
      const WorkerPool pool(threads_, indices, compute, feed, inbox, runtime.rank);
      const std::size_t depth = static_cast<std::size_t>(threads_) + 1;
      std::size_t in_hand = 0;  // blocks received, not done
      for (bool computing = true; computing || uplink.awaited() > 0;) {
        Batch batch;
        if (computing)
          computing = inbox.Take(batch, kIdlePoll);
        else
          std::this_thread::sleep_for(kWaitPoll);
        std::move(batch.results.begin(), batch.results.end(), std::back_inserter(results));
        for (Failure& f : batch.failures) {
          failures.push_back(Failure{f.index, nullptr, f.message});
          control.Add(std::move(f));
        }
        in_hand -= batch.blocks_done;
        while (const std::optional<Range> range = uplink.PollReply()) {
          if (range->end > indices.size())
            throw std::logic_error("Distributor::Run: the ranks' indices differ");
          if (range->begin == range->end)
            feed.Close();
          else if (feed.Push(*range))
            ++in_hand;
        }
        while (!feed.closed() && in_hand + uplink.awaited() < depth)
          uplink.Post(Encode(kRequest, results, failures), true);
      }
    }
    uplink.Post(Encode(kFinal, results, failures), false);
  }

  int threads_;
};

}  // namespace

std::unique_ptr<Distributor> MakeMpiDistributor(int threads) {
  if (!LaunchedByMpiLauncher()) return nullptr;
  const std::lock_guard lock(runtime_mutex);
  if (!runtime.ready) {
    int initialized = 0, finalized = 0, provided = MPI_THREAD_SINGLE;
    MPI_Initialized(&initialized);
    MPI_Finalized(&finalized);
    if (finalized) throw std::logic_error("MakeDistributor: MPI was finalized");
    if (!initialized) {
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
      runtime.owned = true;
      std::atexit(FinalizeMpi);
    } else {
      MPI_Query_thread(&provided);
    }
    runtime.serialized = provided >= MPI_THREAD_SERIALIZED;
    MPI_Comm_dup(MPI_COMM_WORLD, &runtime.comm);  // our messages never meet anybody else's
    PMPI_Comm_rank(runtime.comm, &runtime.rank);  // PMPI_: see kSequentialMumpsStubs
    MPI_Comm_size(runtime.comm, &runtime.size);
    runtime.ready = true;
  }
  if (runtime.finalized) throw std::logic_error("MakeDistributor: after FinalizeDistributor");
  if (runtime.size <= 1) return nullptr;
  return std::make_unique<MpiDistributor>(threads);
}

void FinalizeMpi() {
  const std::lock_guard lock(runtime_mutex);
  if (!runtime.ready || runtime.finalized) return;
  runtime.finalized = true;
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (finalized) return;
  MPI_Comm_free(&runtime.comm);
  if (runtime.owned) PMPI_Finalize();  // PMPI_: see kSequentialMumpsStubs
}

}  // namespace sixdof::detail

#endif  // SIXDOF_WITH_MPI
