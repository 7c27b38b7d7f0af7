#include "sixdof/montecarlo/philox.h"

#include <cstddef>

namespace sixdof {
namespace {

/// One Philox4x32 round as the paper defines it (Salmon et al. 2011): the two products
/// M0 x0 and M1 x2 split into high and low words; the high words are mixed with the other
/// two inputs and the round key, and the words are permuted.
PhiloxCounter PhiloxRound(const PhiloxCounter& x, const PhiloxKey& k) {
  const std::uint64_t product0 = static_cast<std::uint64_t>(kPhiloxM0) * x[0];
  const std::uint64_t product1 = static_cast<std::uint64_t>(kPhiloxM1) * x[2];
  const auto hi0 = static_cast<std::uint32_t>(product0 >> 32);
  const auto lo0 = static_cast<std::uint32_t>(product0);
  const auto hi1 = static_cast<std::uint32_t>(product1 >> 32);
  const auto lo1 = static_cast<std::uint32_t>(product1);
  return {hi1 ^ x[1] ^ k[0], lo1, hi0 ^ x[3] ^ k[1], lo0};
}

/// The block counter of draw block `block` of a stream whose block 0 is `base`. The draw
/// block occupies word 3 only (2^32 blocks per stream).
PhiloxCounter BlockCounter(const PhiloxCounter& base, std::uint64_t block) {
  PhiloxCounter counter = base;
  counter[3] = static_cast<std::uint32_t>(block);
  return counter;
}

std::uint64_t Combine(std::uint32_t low, std::uint32_t high) {
  return static_cast<std::uint64_t>(low) | (static_cast<std::uint64_t>(high) << 32);
}

}  // namespace

PhiloxCounter Philox4x32_10(const PhiloxCounter& counter, const PhiloxKey& key) {
  PhiloxCounter x = counter;
  PhiloxKey k = key;
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      k[0] += kPhiloxW0;  // unsigned: wraps modulo 2^32 as the definition requires
      k[1] += kPhiloxW1;
    }
    x = PhiloxRound(x, k);
  }
  return x;
}

double UniformFromBits(std::uint64_t bits) {
  // k < 2^52, so k + 0.5 has at most 53 significant bits and both steps are exact.
  const std::uint64_t k = bits >> 12;
  constexpr double kScale = 1.0 / 4503599627370496.0;  // 2^-52
  return (static_cast<double>(k) + 0.5) * kScale;
}

SampleStream::SampleStream(std::uint64_t seed, std::uint64_t sample_index,
                           std::uint32_t stream_id)
    : key_{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)},
      base_{static_cast<std::uint32_t>(sample_index),
            static_cast<std::uint32_t>(sample_index >> 32), stream_id, 0u} {}

std::uint64_t SampleStream::BitsAt(std::uint64_t draw) const {
  const PhiloxCounter block = Philox4x32_10(BlockCounter(base_, draw / 2), key_);
  const std::size_t word = 2 * static_cast<std::size_t>(draw % 2);
  return Combine(block[word], block[word + 1]);
}

double SampleStream::UniformAt(std::uint64_t draw) const {
  return UniformFromBits(BitsAt(draw));
}

std::uint64_t SampleStream::NextBits64() {
  // Even draws start a block (computed once, kept for the odd draw that follows).
  if (next_draw_ % 2 == 0) block_ = Philox4x32_10(BlockCounter(base_, next_draw_ / 2), key_);
  const std::size_t word = 2 * static_cast<std::size_t>(next_draw_ % 2);
  ++next_draw_;
  return Combine(block_[word], block_[word + 1]);
}

double SampleStream::NextUniform() { return UniformFromBits(NextBits64()); }

}  // namespace sixdof
