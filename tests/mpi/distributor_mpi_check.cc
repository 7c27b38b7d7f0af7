// The MPI distributor under `mpirun -np 2` (or more): every index delivered exactly once on rank
// 0 with the serial result, for 1 and 2 threads per rank and blocks 1, 7 and 1000; a sample that
// sleeps 0.5 s (on rank 0, on the last rank) does not stall the others; stop(); a failing sample
// (wherever it runs, on the last rank) and a failing done() fail every rank; the broadcasts.
// Each rank prints its failures and exits 1 if it had any (mpirun then fails).
// With --bench [threads [iterations]], it times 2000 CPU-bound samples of about 2 ms (block 8)
// instead: run it with -np 1 and -np 2 (the same iterations) for the parallel efficiency.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "sixdof/study/distributor.h"

namespace {

using namespace std::chrono_literals;
using sixdof::Distributor;

int failures = 0;

void Check(bool ok, const std::string& what, const Distributor& d) {
  if (ok) return;
  ++failures;
  std::fprintf(stderr, "FAILED on rank %d (%d threads): %s\n", d.rank(), d.threads_per_rank(),
               what.c_str());
}

/// A deterministic result of some bytes (with a zero byte: binary data must survive).
std::string Serial(std::size_t index) {
  std::string out = std::to_string(std::sin(static_cast<double>(index)) * 1e6);
  out.push_back('\0');
  out.append(index % 50, static_cast<char>('a' + index % 26));
  return out;
}

std::vector<std::size_t> Strided(std::size_t count) {
  std::vector<std::size_t> indices(count);
  for (std::size_t k = 0; k < count; ++k) indices[k] = 1 + 3 * k;
  return indices;
}

void CheckExactlyOnce(Distributor& d) {
  for (std::size_t block : {1, 7, 1000}) {
    const std::vector<std::size_t> indices = Strided(1001);
    std::map<std::size_t, std::string> seen;
    int duplicates = 0;
    const std::size_t n = d.Run(
        indices, block, Serial,
        [&](std::size_t i, std::string r) { duplicates += !seen.emplace(i, std::move(r)).second; },
        {});
    const std::string where = "block " + std::to_string(block);
    Check(n == indices.size(), where + ": Run returned " + std::to_string(n), d);
    if (!d.is_coordinator()) continue;
    Check(duplicates == 0 && seen.size() == indices.size(), where + ": not every index once", d);
    bool equal = true;
    for (std::size_t i : indices) equal = equal && seen.count(i) && seen[i] == Serial(i);
    Check(equal, where + ": a result differs from the serial one", d);
  }
  Check(d.Run({}, 3, Serial, [](std::size_t, std::string) {}, {}) == 0, "empty indices", d);
}

/// The first sample computed on rank `slow` sleeps 0.5 s, the others 1 ms: the other ranks (and
/// the other threads of rank `slow`) go on meanwhile.
void CheckNoStall(Distributor& d, int slow) {
  const std::size_t count = 400, block = 4;
  std::vector<std::size_t> indices(count);
  for (std::size_t k = 0; k < count; ++k) indices[k] = k;
  const int rank = d.rank();
  std::atomic<bool> slept{false};
  std::map<int, std::set<std::size_t>> blocks;  // rank -> blocks it computed
  std::map<int, std::size_t> samples;
  const auto start = std::chrono::steady_clock::now();
  d.Run(
      indices, block,
      [&](std::size_t) {
        std::this_thread::sleep_for(rank == slow && !slept.exchange(true) ? 500ms : 1ms);
        return std::to_string(rank);
      },
      [&](std::size_t i, std::string r) {
        blocks[std::stoi(r)].insert(i / block);
        ++samples[std::stoi(r)];
      },
      {});
  if (!d.is_coordinator()) return;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t others = 0;
  std::string report;
  for (const auto& [r, n] : samples) {
    if (r != slow) others += n;
    report += " rank " + std::to_string(r) + ": " + std::to_string(blocks[r].size()) + " blocks, " +
              std::to_string(n) + " samples;";
  }
  std::printf("no stall, %d threads/rank, 0.5 s sample on rank %d:%s %.2f s\n",
              d.threads_per_rank(), slow, report.c_str(), seconds);
  // The others' share of the 399 short samples, were the slow thread's time lost: 70 % of it.
  const double fast_threads = (d.ranks() - 1) * d.threads_per_rank();
  const double share = fast_threads / (d.ranks() * d.threads_per_rank() - 1);
  Check(static_cast<double>(others) >= 0.7 * share * (count - 1),
        "the slow sample stalled the others", d);
}

void CheckStop(Distributor& d) {
  std::size_t calls = 0;
  std::set<std::size_t> seen;
  const std::size_t n = d.Run(
      Strided(5000), 4,
      [](std::size_t i) {
        std::this_thread::sleep_for(1ms);
        return Serial(i);
      },
      [&](std::size_t i, std::string) {
        ++calls;
        seen.insert(i);
      },
      [&] { return calls >= 50; });
  const int coordinator_n = d.BroadcastInt(static_cast<int>(n));
  Check(static_cast<int>(n) == coordinator_n, "Run returned different counts on the ranks", d);
  if (d.is_coordinator()) {
    std::printf("stop after 50 results: %zu delivered\n", n);
    Check(n == calls && seen.size() == calls, "stop: the count is not the results delivered", d);
    Check(n >= 50 && n < 1000, "stop: " + std::to_string(n) + " results", d);
  }
  const std::size_t none = d.Run(
      Strided(100), 4, Serial, [](std::size_t, std::string) {}, [] { return true; });
  Check(none == 0, "stop before the start delivered " + std::to_string(none), d);
}

struct SampleError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Samples 301 and 601 fail wherever they run, then the 20th sample computed on the last rank:
/// every rank throws, the original SampleError where the reported sample failed.
void CheckFailure(Distributor& d) {
  for (const bool on_last_rank : {false, true}) {
    std::atomic<int> computed{0};
    std::atomic<bool> thrown_here{false};
    const bool last = d.rank() == d.ranks() - 1;
    std::string message = "no exception";
    bool original = false;
    try {
      d.Run(
          Strided(3000), 5,
          [&](std::size_t i) {
            if (on_last_rank ? last && ++computed == 20 : i == 301 || i == 601) {
              if (on_last_rank || i == 301) thrown_here = true;
              throw SampleError("bad sample " + std::to_string(i));
            }
            std::this_thread::sleep_for(100us);
            return Serial(i);
          },
          [](std::size_t, std::string) {}, {});
    } catch (const SampleError& e) {
      original = true;
      message = e.what();
    } catch (const std::exception& e) {
      message = e.what();
    }
    const std::string expected =
        on_last_rank ? "on rank " + std::to_string(d.ranks() - 1) : "sample 301 failed";
    if (d.is_coordinator()) std::printf("failure: %s\n", message.c_str());
    Check(original == thrown_here.load(),
          "the original exception only where it was thrown: " + message, d);
    Check(original || message.find(expected) != std::string::npos,
          "not the lowest failure: " + message, d);
  }
}

/// done() throws on the 10th result: the coordinator rethrows it, the others fail too.
void CheckDoneFailure(Distributor& d) {
  int calls = 0;
  std::string message = "no exception";
  bool original = false;
  try {
    d.Run(Strided(2000), 4, Serial,
          [&](std::size_t, std::string) {
            if (++calls == 10) throw std::logic_error("done failed");
          },
          {});
  } catch (const std::logic_error& e) {
    original = true;
    message = e.what();
  } catch (const std::exception& e) {
    message = e.what();
  }
  Check(original == d.is_coordinator(), "done() failure: " + message, d);
  Check(message.find("done failed") != std::string::npos, "done() failure: " + message, d);
  if (d.is_coordinator()) Check(calls == 10, "done() called after it threw", d);
}

void CheckBroadcast(Distributor& d) {
  const std::string big(1 << 20, 'x');
  const std::string text =
      d.Broadcast(d.is_coordinator() ? "hello\0world" + big : std::string("ignored"));
  Check(text == "hello\0world" + big, "Broadcast", d);
  Check(d.BroadcastInt(d.is_coordinator() ? 42 : -1) == 42, "BroadcastInt", d);
}

/// About 2 ms of arithmetic for `iterations`.
std::string Busy(std::size_t index, long iterations) {
  double x = static_cast<double>(index);
  for (long k = 0; k < iterations; ++k) x = std::sqrt(x * x + 1.0 + 1e-9 * static_cast<double>(k));
  return std::to_string(x);
}

/// Times 2000 samples of Busy(`iterations`) (block 8); 0: calibrated to ~2 ms on rank 0.
int Bench(int threads, long iterations) {
  const std::unique_ptr<Distributor> d = sixdof::MakeDistributor(threads);
  if (d->is_coordinator() && iterations <= 0) {
    double best = 1e9;  // the fastest of 5 runs of 10^6 iterations
    for (int k = 0; k < 5; ++k) {
      const auto start = std::chrono::steady_clock::now();
      Busy(1, 1000000);
      best = std::min(
          best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    iterations = static_cast<long>(1000000 * 0.002 / best);
  }
  iterations = d->BroadcastInt(static_cast<int>(iterations));
  std::vector<std::size_t> indices(2000);
  for (std::size_t k = 0; k < indices.size(); ++k) indices[k] = k;
  const auto start = std::chrono::steady_clock::now();
  std::size_t n = d->Run(
      indices, 8, [&](std::size_t i) { return Busy(i, iterations); },
      [](std::size_t, std::string) {}, {});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (d->is_coordinator())
    std::printf("bench: %d ranks x %d threads, %zu samples of %ld iterations, block 8: %.3f s\n",
                d->ranks(), d->threads_per_rank(), n, iterations, s);
  sixdof::FinalizeDistributor();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--bench") == 0)
    return Bench(argc > 2 ? std::atoi(argv[2]) : 1, argc > 3 ? std::atol(argv[3]) : 0);
  if (!sixdof::BuiltWithMpi()) {
    std::fprintf(stderr, "the library was built without MPI\n");
    return 1;
  }
  for (int threads : {1, 2}) {
    const std::unique_ptr<Distributor> d = sixdof::MakeDistributor(threads);
    Check(d->ranks() >= 2, "not under mpirun with 2 or more ranks", *d);
    if (d->ranks() < 2) return 1;
    CheckBroadcast(*d);
    CheckExactlyOnce(*d);
    CheckNoStall(*d, 0);
    CheckNoStall(*d, d->ranks() - 1);
    CheckStop(*d);
    CheckFailure(*d);
    CheckDoneFailure(*d);
  }
  sixdof::FinalizeDistributor();
  std::printf("rank %s: %d failures\n", failures ? "FAILED" : "ok", failures);
  return failures ? 1 : 0;
}
