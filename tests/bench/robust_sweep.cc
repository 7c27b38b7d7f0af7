// The objective of a robust design and of its nominal counterpart along one design variable,
// the others fixed: the sweep that shows where the optimum lies (problems/optimize/finner_robust
// README). Not a test.
//
//   build/tests/sixdof_robust_sweep OPTIMIZE.toml VARIABLE_INDEX FROM TO STEPS x0 x1 ... [THREADS]
//
// prints one CSV row per point: the variable, the robust objective and each term (statistics
// over the N samples), then the nominal counterpart's objective and terms.

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "sixdof/core/error.h"
#include "sixdof/optimization/design_problem.h"
#include "sixdof/optimization/load_optimization.h"
#include "sixdof/optimization/robust_validation.h"

int main(int argc, char** argv) {
  using namespace sixdof;
  if (argc < 7) {
    std::cerr << "usage: " << argv[0] << " OPTIMIZE.toml VARIABLE_INDEX FROM TO STEPS x0 x1 ... [THREADS]\n";
    return 2;
  }
  try {
    const OptimizationSpec spec = LoadOptimization(argv[1]);
    const std::size_t index = std::strtoul(argv[2], nullptr, 10);
    const double from = std::atof(argv[3]), to = std::atof(argv[4]);
    const int steps = std::atoi(argv[5]);
    std::vector<double> x;
    for (std::size_t i = 0; i < spec.variables.size(); ++i) x.push_back(std::atof(argv[6 + i]));
    const int threads = argc > 6 + static_cast<int>(x.size()) ? std::atoi(argv[6 + x.size()]) : 2;
    DesignProblem robust(spec);
    DesignProblem nominal(NominalCounterpart(spec));
    const auto distributor = MakeLocalDistributor(threads);
    robust.set_distributor(distributor.get());
    std::printf("%s,objective", spec.variables[index].path.c_str());
    for (const ObjectiveTermSpec& t : spec.objective) std::printf(",%s", t.statistic.Label(t.metric.name).c_str());
    std::printf(",nominal_objective");
    for (const ObjectiveTermSpec& t : spec.objective) std::printf(",nominal %s", t.metric.name.c_str());
    std::printf("\n");
    for (int k = 0; k <= steps; ++k) {
      x[index] = from + (to - from) * k / steps;
      const Evaluation r = robust.Evaluate(x, false), n = nominal.Evaluate(x, false);
      std::printf("%.6g,%.9g", x[index], r.ok ? robust.UserObjective(r) : NAN);
      for (std::size_t t = 0; t < spec.objective.size(); ++t) std::printf(",%.9g", r.ok ? r.metrics[t] : NAN);
      std::printf(",%.9g", n.ok ? nominal.UserObjective(n) : NAN);
      for (std::size_t t = 0; t < spec.objective.size(); ++t) std::printf(",%.9g", n.ok ? n.metrics[t] : NAN);
      std::printf("\n");
      std::fflush(stdout);
    }
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
