#pragma once
// Bytes of the study layer's messages (the MPI distributor's, the robust design's sample
// results): 8-byte integers and doubles in native byte order (a homogeneous cluster) and
// length-prefixed byte strings, read back by ByteReader, which throws on a truncated message.

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace sixdof::detail {

/// Appends `v` (8 bytes) / `x` (its 8 bytes, exact) / `bytes` (its size, then itself) to `out`.
inline void PutU64(std::string& out, std::uint64_t v) { out.append(reinterpret_cast<const char*>(&v), 8); }
inline void PutDouble(std::string& out, double x) { out.append(reinterpret_cast<const char*>(&x), 8); }
inline void PutBytes(std::string& out, const std::string& bytes) {
  PutU64(out, bytes.size());
  out += bytes;
}

/// Reads what PutU64 / PutDouble / PutBytes wrote; a truncated message throws
/// std::runtime_error("<what>: truncated message").
class ByteReader {
 public:
  ByteReader(const std::string& in, const char* what) : in_(in), what_(what) {}
  std::uint64_t U64() {
    std::uint64_t v;
    Take(&v);
    return v;
  }
  double Double() {
    double v;
    Take(&v);
    return v;
  }
  std::string Bytes() {
    const std::uint64_t n = U64();
    Need(n);
    pos_ += n;
    return in_.substr(pos_ - n, n);
  }

 private:
  template <class V>
  void Take(V* v) {
    Need(8);
    std::memcpy(v, in_.data() + pos_, 8);
    pos_ += 8;
  }
  void Need(std::uint64_t n) const {
    if (n > in_.size() - pos_) throw std::runtime_error(std::string(what_) + ": truncated message");
  }
  const std::string& in_;
  const char* what_;
  std::size_t pos_ = 0;
};

}  // namespace sixdof::detail
