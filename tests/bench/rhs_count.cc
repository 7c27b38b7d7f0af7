// Instruction-count probe for the right-hand side (README "Performance"): evaluates it N times
// on one of the benchmark scenarios, for a count under callgrind that does not depend on the
// machine's load:
//   valgrind --tool=callgrind --toggle-collect='*CalcTimeDerivatives*' \
//       build/tests/sixdof_rhs_count full|nesc09 double|jet N
// and divide the collected instructions by N.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/bench_scenarios.h"
#include "sixdof/core/scalar.h"
#include "sixdof/dynamics/dynamics.h"

namespace {

template <typename T>
int Run(bool full, long n) {
  using namespace sixdof;
  const Scenario<T> s = full ? bench::FullTableVehicle<T>(BodyAxes::kRolling, 100.0)
                             : bench::Case9<T>();
  StateVector<T> y = bench::Seeded(s.initial_state, full ? 3 : 0);
  double sum = 0.0;
  for (long i = 0; i < n; ++i) {
    const StateVector<T> ydot = CalcTimeDerivatives(s.model, T(full ? 0.5 : 1.0), y);
    sum += Value(ydot(4));
    y(0) += 1e-9 * Value(ydot(0));  // a dependence, so no evaluation is hoisted
  }
  std::printf("%ld evaluations (checksum %.17g)\n", n, sum);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: sixdof_rhs_count full|nesc09 double|jet N\n");
    return 2;
  }
  const bool full = std::string(argv[1]) == "full";
  const long n = std::atol(argv[3]);
  return std::string(argv[2]) == "jet" ? Run<sixdof::Jet>(full, n) : Run<double>(full, n);
}
