// Speed of the core: one right-hand-side evaluation (double and Jet) and whole runs.
// Run: build/tests/sixdof_bench --benchmark_filter=. (README "Performance").

#include <benchmark/benchmark.h>

#include "sixdof/core/scalar.h"
#include "sixdof/dynamics/dynamics.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/simulation/simulate.h"
#include "bench/bench_scenarios.h"
#include "support/reference.h"

namespace sixdof {
namespace {

using bench::Case9;

template <typename T>
void BM_RightHandSide(benchmark::State& state) {
  const Scenario<T> s = Case9<T>();
  StateVector<T> y = bench::Seeded(s.initial_state, 0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(y);
    StateVector<T> ydot = CalcTimeDerivatives(s.model, T(1.0), y);
    benchmark::DoNotOptimize(ydot);
  }
}
BENCHMARK(BM_RightHandSide<double>)->Name("rhs/nesc09/double");
BENCHMARK(BM_RightHandSide<Jet>)->Name("rhs/nesc09/jet4");

/// The shipped problem file of NESC case 9, as `sixdof run` sees it (without file output).
void BM_NescCase9Run(benchmark::State& state) {
  const ProblemSpec spec = LoadProblem(testing::SourceDir() / "problems/nesc/atmos_09.toml");
  ValidateProblem(spec);
  const Scenario<double> scenario = BuildScenario<double>(spec);
  long steps = 0;
  for (auto _ : state) {
    const SimulationResult<double> r = Simulate(scenario);
    steps = r.stats.steps;
    benchmark::DoNotOptimize(r.samples.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_NescCase9Run)->Name("run/nesc09/double")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sixdof
