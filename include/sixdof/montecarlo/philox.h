#pragma once
// Reproducible random numbers for the Monte Carlo dispersion analysis.
//
// Why a counter-based generator (Philox4x32-10, Salmon, Moraes, Dror and Shaw, "Parallel
// random numbers: as easy as 1, 2, 3", SC'11): its output is a pure function
// Philox(counter, key) of a 128-bit counter and a 64-bit key, with no hidden state.
//  - Nothing to split or hand out: a sequential generator (Mersenne Twister, PCG) has to be
//    advanced or "jumped" to give each thread its own part of the sequence, and the numbers a
//    sample sees then depend on how the work was divided. Here sample i simply uses the
//    counters that carry i.
//  - Any sample directly: sample 81234 is drawn without drawing samples 0..81233 first, so a
//    failing or interesting sample is re-run alone, by index.
//  - Same numbers on any partition of the work: 1 thread, N threads and M MPI ranks draw the
//    same inputs for sample i whatever samples they were given, in whatever order, so their
//    results are byte-identical (the arithmetic is integer, then one exact scaling).
//
// Counter layout of a SampleStream: key = seed (low word, high word); counter = (sample
// index low word, sample index high word, stream id, draw block). Use one stream id per
// independent purpose inside a sample (for instance one per dispersed input or correlated
// group, by its position in the problem file) so that adding a dispersed input does not
// shift the numbers every other input draws.

#include <array>
#include <cstdint>

namespace sixdof {

/// A Philox4x32 counter (four 32-bit words, word 0 first).
using PhiloxCounter = std::array<std::uint32_t, 4>;
/// A Philox4x32 key (two 32-bit words, word 0 first).
using PhiloxKey = std::array<std::uint32_t, 2>;

/// Philox4x32 multipliers and Weyl key increments (Salmon et al. 2011).
inline constexpr std::uint32_t kPhiloxM0 = 0xD2511F53u;
inline constexpr std::uint32_t kPhiloxM1 = 0xCD9E8D57u;
inline constexpr std::uint32_t kPhiloxW0 = 0x9E3779B9u;
inline constexpr std::uint32_t kPhiloxW1 = 0xBB67AE85u;

/// The Philox4x32-10 bijection: ten rounds of the Philox S-box on `counter`, the key bumped
/// by (W0, W1) between rounds. The same (counter, key) always gives the same four words, on
/// every platform (pure 32/64-bit unsigned integer arithmetic).
PhiloxCounter Philox4x32_10(const PhiloxCounter& counter, const PhiloxKey& key);

/// The uniform random numbers of one (seed, sample, stream): the draw-th number of the
/// stream is a function of (seed, sample_index, stream_id, draw) alone. Each Philox block
/// gives two 64-bit words, i.e. two uniforms; a stream holds 2^33 of them (a stream used for
/// more would repeat from its start: far beyond any dispersion's needs).
class SampleStream {
 public:
  /// The stream `stream_id` of sample `sample_index` for the analysis seed `seed`.
  SampleStream(std::uint64_t seed, std::uint64_t sample_index, std::uint32_t stream_id);

  /// The next uniform double of the stream, in the open interval (0, 1); see UniformAt.
  double NextUniform();

  /// The next 64 random bits of the stream (the bits NextUniform scales).
  std::uint64_t NextBits64();

  /// The uniform number `draw` (0-based) of the stream, without disturbing the
  /// position of NextUniform: (k + 0.5) 2^-52 with k the top 52 bits of the draw's 64-bit
  /// word. Every value is exact, lies in [2^-53, 1 - 2^-53] (never 0 or 1, so a quantile
  /// is always finite), and 1 - u is again a possible value. (53 bits, (k + 0.5) 2^-53,
  /// cannot stay open: above 0.5 doubles are 2^-53 apart, so the top k rounds to 1.0.)
  double UniformAt(std::uint64_t draw) const;

  /// The 64 random bits of draw number `draw` (0-based) of the stream: words 2 (draw % 2)
  /// (low half) and 2 (draw % 2) + 1 (high half) of block draw / 2.
  std::uint64_t BitsAt(std::uint64_t draw) const;

  /// How many numbers NextUniform / NextBits64 have returned so far.
  std::uint64_t draws() const { return next_draw_; }

 private:
  PhiloxKey key_;
  PhiloxCounter base_;  ///< counter of block 0: (index low, index high, stream id, 0)
  std::uint64_t next_draw_ = 0;
  PhiloxCounter block_{};  ///< output of block next_draw_ / 2 once next_draw_ is odd
};

/// Maps 64 random bits to the uniform double (k + 0.5) 2^-52, k = bits >> 12, in (0, 1).
double UniformFromBits(std::uint64_t bits);

}  // namespace sixdof
