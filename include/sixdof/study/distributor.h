#pragma once
// The work distributor of a Monte Carlo study: runs independent samples (indices) on threads
// and, when built with MPI and launched by mpirun, on MPI ranks, handing out blocks of
// consecutive samples dynamically (a rank or thread that is done takes the next block, so a
// long sample never stalls the others) and delivering every result to the coordinator (rank 0),
// incrementally, on the thread that called Run. No MPI type appears here: a program using it
// needs no MPI headers, and a plain (non-mpirun) run needs no MPI runtime.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sixdof {

/// Computes sample `index` and returns its result as bytes (the caller serializes). Called
/// concurrently from several threads of every rank: it must be thread-safe. Failures are
/// expected to be encoded in the result; an exception stops the run (see Distributor::Run).
using SampleCompute = std::function<std::string(std::size_t index)>;
/// Receives a result on the coordinator only, serially, on the thread that called Run, in
/// completion order (not index order).
using SampleDone = std::function<void(std::size_t index, std::string result)>;
/// Polled on the coordinator only, on the thread that called Run, after each batch of results
/// and at least every 5 ms: once it returns true no new block is handed out (to any rank), and
/// Run returns when the blocks already handed out are done (e.g. on SIGINT). An empty function
/// never stops.
using StopRequested = std::function<bool()>;

class Distributor {
 public:
  virtual ~Distributor() = default;
  /// Whether this process is the coordinator (rank 0; always true without MPI): the one that
  /// receives the results, reads the input files and writes the output.
  virtual bool is_coordinator() const = 0;
  /// This process's rank in [0, ranks()) (0 without MPI).
  virtual int rank() const = 0;
  /// The number of processes (1 without MPI).
  virtual int ranks() const = 0;
  /// The number of threads computing samples on each rank.
  virtual int threads_per_rank() const = 0;

  /// Computes compute(i) for every i of `indices` (every rank passes the same list and block)
  /// and calls done(i, result) on the coordinator for each. Blocks of `block` (>= 1) consecutive
  /// entries of `indices` are handed out dynamically. Returns when every index is done or, once
  /// stop() has returned true, when the blocks already handed out are done. Returns the number
  /// of results delivered to done() (the coordinator's count, on every rank).
  /// If compute throws, no new block is handed out either, the running ones finish (their
  /// results are delivered) and Run rethrows the exception of the lowest failing index: the
  /// original on the rank where it was thrown, a std::runtime_error with its message on the
  /// others, so that every rank fails alike. An exception from done() or stop() is rethrown the
  /// same way after the shutdown. With MPI, Run is collective: every rank must call it, and
  /// one Run or Broadcast at a time per process (any thread; the calling thread waits, polling,
  /// while Run's own threads compute).
  virtual std::size_t Run(const std::vector<std::size_t>& indices, std::size_t block,
                          const SampleCompute& compute, const SampleDone& done,
                          const StopRequested& stop) = 0;

  /// The coordinator's `text` on every rank (rank 0 reads the input files, the others parse the
  /// text it sends). Collective with MPI; the identity without.
  virtual std::string Broadcast(std::string text) = 0;
  /// The coordinator's `value` on every rank (e.g. the exit code, which must be the same on
  /// every rank). Collective with MPI; the identity without.
  virtual int BroadcastInt(int value) = 0;
};

/// A distributor on `threads` (>= 1) threads of this process; the calling thread of Run only
/// collects the results (it computes nothing), so `threads` is the number of busy cores.
std::unique_ptr<Distributor> MakeLocalDistributor(int threads);

/// An MPI distributor with `threads` (>= 1) computing threads per rank when the library was
/// built with MPI and the process was launched by an MPI launcher (mpirun / mpiexec / srun:
/// detected by OMPI_COMM_WORLD_SIZE, PMIX_RANK, PMI_RANK or PMI_SIZE in the environment) with
/// more than one rank; else MakeLocalDistributor(threads). MPI is initialized on the first call
/// that finds a launcher (MPI_THREAD_SERIALIZED requested) and finalized by
/// FinalizeDistributor() or, at the latest, at exit. Every rank must call it.
std::unique_ptr<Distributor> MakeDistributor(int threads);

/// Whether the library was built with MPI (SIXDOF_WITH_MPI).
bool BuiltWithMpi();

/// Finalizes MPI if MakeDistributor initialized it (collective: every rank calls it, after its
/// last Run / Broadcast; no distributor may be used afterwards). Idempotent, and a no-op
/// without MPI; it also runs at exit if not called before. Call it before returning from main
/// when the exit code is decided, so that every rank finalizes alike.
void FinalizeDistributor();

}  // namespace sixdof
