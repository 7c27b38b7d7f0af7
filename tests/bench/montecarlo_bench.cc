// Cost of the Monte Carlo (README "Monte Carlo"):
//   montecarlo/sample/basic_finner   one sample of problems/montecarlo/basic_finner_dispersion
//                                    (draw, 5 s flight through roll resonance, metrics) on one
//                                    core: items/s is samples per second per core
//   montecarlo/simulation/demo_impact  one double flight of the demo impact study's nominal
//   montecarlo/linear/demo_impact    the whole linear covariance analysis of that study (one
//                                    Jet flight for 4 inputs, central differences for the wind)
// The parallel efficiencies (2 threads, mpirun -np 2) are tests/bench/montecarlo_scaling.sh's.
// Run: build/tests/sixdof_bench --benchmark_filter=montecarlo

#include <benchmark/benchmark.h>

#include "sixdof/montecarlo/linear_covariance.h"
#include "sixdof/montecarlo/load_montecarlo.h"
#include "sixdof/montecarlo/montecarlo_study.h"
#include "support/reference.h"

namespace sixdof {
namespace {

MonteCarloStudy Load(const char* name) {
  return MonteCarloStudy(LoadMonteCarlo(testing::SourceDir() / "problems/montecarlo" / name /
                                        "montecarlo.toml"));
}

void BM_SampleBasicFinner(benchmark::State& state) {
  const MonteCarloStudy study = Load("basic_finner_dispersion");
  std::uint64_t index = 0;
  for (auto _ : state) {
    const SampleRecord record = study.Compute(index++ % 1000);
    if (!record.ok()) state.SkipWithError(record.message.c_str());
    benchmark::DoNotOptimize(record);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_SampleBasicFinner)->Name("montecarlo/sample/basic_finner")->Unit(benchmark::kMillisecond);

void BM_SimulationDemoImpact(benchmark::State& state) {
  const MonteCarloStudy study = Load("demo_impact");
  const std::vector<double> x = study.design().ProblemValues(study.design().Means());
  for (auto _ : state) benchmark::DoNotOptimize(study.evaluator().Evaluate(x, false));
}
BENCHMARK(BM_SimulationDemoImpact)->Name("montecarlo/simulation/demo_impact")->Unit(benchmark::kMillisecond);

void BM_LinearDemoImpact(benchmark::State& state) {
  const MonteCarloStudy study = Load("demo_impact");
  for (auto _ : state) {
    const LinearCovariance linear = RunLinearCovariance(study);
    if (!linear.ok()) state.SkipWithError(linear.message.c_str());
    benchmark::DoNotOptimize(linear);
  }
}
BENCHMARK(BM_LinearDemoImpact)->Name("montecarlo/linear/demo_impact")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sixdof
