// The report's table model: one right-hand-side evaluation with the full coefficient set
// (2-D tables in Mach and alpha_bar, 3-D tables for the five roll-dependent coefficients),
// and the step-count saving of non-rolling axes for a fast spinner (report option a).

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

using bench::FullTableVehicle;

template <typename T>
void BM_FullTableRhs(benchmark::State& state) {
  const Scenario<T> s = FullTableVehicle<T>(BodyAxes::kRolling, 100.0);
  StateVector<T> y = bench::Seeded(s.initial_state, 3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(y);
    StateVector<T> ydot = CalcTimeDerivatives(s.model, T(0.5), y);
    benchmark::DoNotOptimize(ydot);
  }
}
BENCHMARK(BM_FullTableRhs<double>)->Name("rhs/nol_full_tables/double");
BENCHMARK(BM_FullTableRhs<Jet>)->Name("rhs/nol_full_tables/jet4");

/// 1 s of flight of a fast spinner (800 rad/s) in rolling and non-rolling axes.
void BM_SpinnerAxes(benchmark::State& state) {
  const BodyAxes axes = state.range(0) == 1 ? BodyAxes::kRolling : BodyAxes::kNonrolling;
  const Scenario<double> s = FullTableVehicle<double>(axes, 800.0);
  long steps = 0;
  for (auto _ : state) {
    const SimulationResult<double> r = Simulate(s);
    steps = r.stats.steps;
    benchmark::DoNotOptimize(r.samples.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_SpinnerAxes)->Arg(1)->Arg(0)->ArgName("rolling")->Unit(benchmark::kMillisecond);

/// The .308 match bullet (16300 rad/s) over its 2.5 s problem, in either axes: the report's
/// claim that non-rolling axes allow a much larger step for a fast spinner.
void BM_BulletAxes(benchmark::State& state) {
  const std::string axes = state.range(0) == 1 ? "rolling" : "nonrolling";
  ProblemSpec spec = LoadProblem(testing::SourceDir() / "problems/spin_stabilized/sierra_308.toml",
                                 {"dynamics.body_axes=" + axes});
  ValidateProblem(spec);
  const Scenario<double> s = BuildScenario<double>(spec);
  long steps = 0;
  for (auto _ : state) {
    const SimulationResult<double> r = Simulate(s);
    steps = r.stats.steps;
    benchmark::DoNotOptimize(r.samples.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_BulletAxes)->Arg(1)->Arg(0)->ArgName("rolling")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sixdof
