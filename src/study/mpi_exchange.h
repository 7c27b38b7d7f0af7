#pragma once
// The messages of the MPI distributor (src/study/mpi_distributor.cc; included only with
// SIXDOF_WITH_MPI): a worker rank's message to rank 0 is its kind (request or final), the results
// and the failures it finished since its last message; rank 0 answers a request with one block
// (positions [begin, end) of the indices; empty: no more). Native byte order (a homogeneous
// cluster). Waits poll with sleeps: OpenMPI's blocking calls spin at 100 % CPU, which would take
// a core from the computing threads.

#define OMPI_SKIP_MPICXX 1  // the C API only (no deprecated C++ bindings)
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <climits>
#include <cstdint>
#include <cstring>
#include <list>
#include <stdexcept>

#include "study/byte_stream.h"
#include "study/distributor_internal.h"

namespace sixdof::detail::mpi {

constexpr int kTagUp = 1;    // worker -> rank 0: results + request or final
constexpr int kTagDown = 2;  // rank 0 -> worker: a block
constexpr auto kIdlePoll = std::chrono::microseconds(1000);  // while samples are computed
constexpr auto kWaitPoll = std::chrono::microseconds(100);   // short waits (sends, broadcasts)
enum Kind : std::uint64_t { kRequest = 0, kFinal = 1 };

using detail::PutBytes;
using detail::PutU64;

/// detail::ByteReader of the distributor's messages.
class Reader : public detail::ByteReader {
 public:
  explicit Reader(const std::string& in) : detail::ByteReader(in, "MPI distributor") {}
};

/// `n` as an MPI count; throws std::length_error over INT_MAX.
inline int CheckedCount(std::size_t n) {
  if (n > static_cast<std::size_t>(INT_MAX))
    throw std::length_error("MPI distributor: message over 2 GiB");
  return static_cast<int>(n);
}

/// Waits for `request`, polling.
inline void WaitPolling(MPI_Request& request) {
  for (int flag = 0; MPI_Test(&request, &flag, MPI_STATUS_IGNORE), !flag;)
    std::this_thread::sleep_for(kWaitPoll);
}

/// MPI_Bcast from rank 0, polling.
inline void BroadcastPolling(void* data, int count, MPI_Datatype type, MPI_Comm comm) {
  MPI_Request request;
  MPI_Ibcast(data, count, type, 0, comm, &request);
  WaitPolling(request);
}

/// Rank 0's side of the exchange: answers requests from `feed` and puts the results in `inbox`
/// (one of its producers, done when every worker rank sent its final message).
class Service {
 public:
  Service(MPI_Comm comm, int ranks, BlockFeed& feed, Inbox& inbox)
      : comm_(comm), workers_(ranks - 1), feed_(feed), inbox_(inbox) {}
  /// Whether every worker rank sent its final message.
  bool finished() const { return finals_ == workers_; }
  /// Serves until every worker rank is done.
  void Loop() {
    while (!finished())
      if (!Poll()) std::this_thread::sleep_for(kIdlePoll);
  }
  /// Handles the pending messages, if any (false: none).
  bool Poll() {
    bool handled = false;
    while (!finished()) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagUp, comm_, &flag, &status);
      if (!flag) return handled;
      int size = 0;
      MPI_Get_count(&status, MPI_BYTE, &size);
      std::string message(static_cast<std::size_t>(size), '\0');
      MPI_Recv(message.data(), size, MPI_BYTE, status.MPI_SOURCE, kTagUp, comm_, MPI_STATUS_IGNORE);
      Handle(status.MPI_SOURCE, message);
      handled = true;
    }
    if (!reported_) inbox_.ProducerDone();
    reported_ = true;
    return handled;
  }

 private:
  void Handle(int source, const std::string& message) {
    Reader in(message);
    const std::uint64_t kind = in.U64();
    for (std::uint64_t n = in.U64(); n > 0; --n) {
      const std::uint64_t index = in.U64();
      inbox_.Add(index, in.Bytes());
    }
    for (std::uint64_t n = in.U64(); n > 0; --n) {
      const std::uint64_t index = in.U64();
      inbox_.AddFailure(Failure{index, nullptr, in.Bytes()});
      feed_.Close();
    }
    if (kind == kFinal) {
      ++finals_;
      return;
    }
    const Range range = feed_.Next().value_or(Range{});
    const std::uint64_t reply[2] = {range.begin, range.end};
    MPI_Send(reply, 2, MPI_UINT64_T, source, kTagDown, comm_);
  }

  MPI_Comm comm_;
  int workers_;
  int finals_ = 0;
  bool reported_ = false;
  BlockFeed& feed_;
  Inbox& inbox_;
};

/// A worker rank's messages to rank 0: the sends in flight and the replies awaited (in order).
class Uplink {
 public:
  explicit Uplink(MPI_Comm comm) : comm_(comm) {}
  /// Waits for the sends in flight.
  ~Uplink() {
    for (Send& s : sends_) WaitPolling(s.request);
  }
  /// Sends `message` (results so far); with `request`, a block is expected in reply.
  void Post(std::string message, bool request) {
    if (request) {
      Reply& r = replies_.emplace_back();
      MPI_Irecv(r.range, 2, MPI_UINT64_T, 0, kTagDown, comm_, &r.request);
    }
    Send& s = sends_.emplace_back();
    s.data = std::move(message);
    MPI_Isend(s.data.data(), CheckedCount(s.data.size()), MPI_BYTE, 0, kTagUp, comm_, &s.request);
  }
  /// The oldest reply if it arrived; frees the completed sends.
  std::optional<Range> PollReply() {
    std::erase_if(sends_, [](Send& s) {
      int flag = 0;
      MPI_Test(&s.request, &flag, MPI_STATUS_IGNORE);
      return flag != 0;
    });
    int flag = 0;
    if (replies_.empty() || (MPI_Test(&replies_.front().request, &flag, MPI_STATUS_IGNORE), !flag))
      return std::nullopt;
    const Range range{replies_.front().range[0], replies_.front().range[1]};
    replies_.pop_front();
    return range;
  }
  /// The number of replies awaited.
  std::size_t awaited() const { return replies_.size(); }

 private:
  struct Send {
    std::string data;
    MPI_Request request;
  };
  struct Reply {
    std::uint64_t range[2];
    MPI_Request request;
  };
  MPI_Comm comm_;
  std::list<Send> sends_;  // lists: the buffers stay in place while MPI uses them
  std::list<Reply> replies_;
};

/// A message to rank 0: kind, the results, the failures; empties both.
inline std::string Encode(Kind kind, std::vector<std::pair<std::size_t, std::string>>& results,
                          std::vector<Failure>& failures) {
  std::string out;
  PutU64(out, kind);
  PutU64(out, results.size());
  for (const auto& [index, bytes] : results) {
    PutU64(out, index);
    PutBytes(out, bytes);
  }
  PutU64(out, failures.size());
  for (const Failure& f : failures) {
    PutU64(out, f.index);
    PutBytes(out, f.message);
  }
  results.clear();
  failures.clear();
  return out;
}

}  // namespace sixdof::detail::mpi
