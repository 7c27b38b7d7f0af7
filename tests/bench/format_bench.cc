// Shortest round-trip number text (issue #16 item 1: half of the instructions of
// `sixdof run problems/nesc/atmos_09.toml` were trajectory.csv's numbers): FormatNumber
// (core/format_number.cc, Dragonbox) against std::to_chars, which writes the same bytes, on
// 4096 numbers of trajectory-like magnitudes (normal deviates times 10^-3 ... 10^4).
// Run: build/tests/sixdof_bench --benchmark_filter=format/ --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include <charconv>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "sixdof/core/format_number.h"

namespace sixdof {
namespace {

std::vector<double> TrajectoryLikeNumbers() {
  std::mt19937_64 random(16);
  std::normal_distribution<double> deviate(0.0, 1.0);
  std::vector<double> numbers(4096);
  for (double& x : numbers) x = deviate(random) * std::pow(10.0, static_cast<int>(random() % 8) - 3);
  return numbers;
}

/// Appends every number of the set to one text per iteration with `append(x, &text)`.
template <typename Append>
void FormatAll(benchmark::State& state, Append append) {
  const std::vector<double> numbers = TrajectoryLikeNumbers();
  std::string text;
  text.reserve(numbers.size() * 25);
  for (auto _ : state) {
    text.clear();
    for (double x : numbers) append(x, &text);
    benchmark::DoNotOptimize(text.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * numbers.size()));
}

void BM_FormatNumber(benchmark::State& state) { FormatAll(state, AppendNumber); }
BENCHMARK(BM_FormatNumber)->Name("format/number");

void BM_ToChars(benchmark::State& state) {
  FormatAll(state, [](double x, std::string* text) {
    char buffer[64];
    text->append(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
  });
}
BENCHMARK(BM_ToChars)->Name("format/std_to_chars");

}  // namespace
}  // namespace sixdof
