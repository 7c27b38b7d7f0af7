// Work-precision study (README "Performance", issue #16 item 3): final-state error against
// right-hand-side evaluations and wall time, for RK4, DOPRI5, DOP853, FNOL-3 and (when built
// with libsundials-dev) CVODE Adams and BDF, on NESC cases 2 and 9, the Basic Finner
// resonance problem and the .308 spinner, each flown to its final time without events or
// output samples (the methods' own work only), against a tight DOP853 reference.
//   build/tests/sixdof_work_precision > results/work_precision/work_precision.csv
//   gnuplot -c tests/bench/work_precision.gp results/work_precision/work_precision.csv \
//       results/work_precision/work_precision
// Error: the largest of |dp| / |p_ref - p_0|, |dv| / |v_ref|, max |d l_B|, |dw| / max(|w_ref|,
// 1 rad/s) at the final time. Wall time: the minimum of three runs (a shared machine).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "sixdof/core/scalar.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/simulation/simulate.h"
#include "support/reference.h"
#include "support/state_error.h"
#ifdef SIXDOF_WITH_CVODE
#include "bench/cvode_runner.h"
#endif

namespace sixdof {
namespace {

struct Outcome {
  bool ok = false;
  StateVector<double> y;
  long rhs = 0;
  long steps = 0;
};

Scenario<double> LoadFlight(const std::string& file) {
  const ProblemSpec spec = LoadProblem(testing::SourceDir() / file);
  ValidateProblem(spec);
  Scenario<double> s = BuildScenario<double>(spec);
  s.output = OutputOptions{};
  s.output.every_s = 0.0;
  s.termination.altitude_m.reset();
  s.termination.total_aoa_rad.reset();
  s.integrator.max_steps = 50000000;
  return s;
}

Outcome Fly(const Scenario<double>& s) {
  const SimulationResult<double> r = Simulate(s);
  return {r.ok() && r.final_sample().time_s == s.termination.time_s, r.final_sample().state,
          r.stats.rhs_evaluations, r.stats.steps};
}

using testing::FinalStateError;

/// Runs `fly` three times; prints one CSV row.
void Measure(const std::string& problem, const std::string& method, double parameter,
             const std::function<Outcome()>& fly, const StateVector<double>& ref,
             const StateVector<double>& y0) {
  Outcome o;
  double best = 1e300;
  for (int k = 0; k < 3; ++k) {
    const auto start = std::chrono::steady_clock::now();
    o = fly();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  const double e = o.ok ? FinalStateError(o.y, ref, y0) : NAN;
  std::printf("%s,%s,%.3g,%ld,%ld,%.6g,%.4g\n", problem.c_str(), method.c_str(), parameter, o.rhs,
              o.steps, best, e);
  std::fflush(stdout);
}

void Study(const std::string& name, const std::string& file) {
  const Scenario<double> base = LoadFlight(file);
  const StateVector<double>& y0 = base.initial_state;
  Scenario<double> s = base;
  s.integrator.method = IntegratorMethod::kDop853;
  s.integrator.relative_tolerance = s.integrator.absolute_tolerance = 1e-14;
  const Outcome ref = Fly(s);
  s.integrator.relative_tolerance = s.integrator.absolute_tolerance = 1e-13;
  const Outcome check = Fly(s);
  std::fprintf(stderr, "%s: reference DOP853 1e-14 (%ld steps); 1e-13 differs by %.2e\n",
               name.c_str(), ref.steps, FinalStateError(check.y, ref.y, y0));
  const std::vector<double> tolerances = {1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12};
  const std::pair<const char*, IntegratorMethod> adaptive[] = {
      {"dopri5", IntegratorMethod::kDopri5}, {"dop853", IntegratorMethod::kDop853}};
  for (const auto& [label, method] : adaptive) {
    for (const double tol : tolerances) {
      Scenario<double> a = base;
      a.integrator.method = method;
      a.integrator.relative_tolerance = a.integrator.absolute_tolerance = tol;
      Measure(name, label, tol, [&] { return Fly(a); }, ref.y, y0);
    }
  }
  for (int ene = 3; ene <= 11; ++ene) {
    Scenario<double> a = base;
    a.integrator.method = IntegratorMethod::kFnol3;
    a.integrator.fnol3_ene = ene;
    a.integrator.fnol3_error_control = 0.0;  // relative
    a.integrator.fixed_step_s = 1e-3;
    Measure(name, "fnol3", std::pow(10.0, -ene), [&] { return Fly(a); }, ref.y, y0);
  }
  const double span = base.termination.time_s - Value(base.initial_time_s);
  for (int k = 0; k <= 8; ++k) {
    Scenario<double> a = base;
    a.integrator.method = IntegratorMethod::kRk4;
    a.integrator.fixed_step_s = span / (100.0 * std::pow(2.0, k));
    Measure(name, "rk4", a.integrator.fixed_step_s, [&] { return Fly(a); }, ref.y, y0);
  }
#ifdef SIXDOF_WITH_CVODE
  const std::pair<const char*, bench::CvodeMethod> cvode[] = {
      {"cvode_adams", bench::CvodeMethod::kAdams}, {"cvode_bdf", bench::CvodeMethod::kBdf}};
  for (const auto& [label, method] : cvode) {
    for (const double tol : tolerances) {
      Measure(name, label, tol, [&] {
        const bench::CvodeRun r = bench::RunCvode(base, method, tol);
        return Outcome{r.ok, r.final_state, r.rhs_evaluations, r.steps};
      }, ref.y, y0);
    }
  }
#endif
}

}  // namespace
}  // namespace sixdof

int main(int argc, char** argv) {
  const std::string only = argc > 1 ? argv[1] : "";
  std::printf("problem,method,tolerance,rhs_evaluations,steps,wall_s,error\n");
  const std::pair<const char*, const char*> problems[] = {
      {"nesc02", "problems/nesc/atmos_02.toml"},
      {"nesc09", "problems/nesc/atmos_09.toml"},
      {"basic_finner", "problems/basic_finner/problem.toml"},
      {"sierra_308", "problems/spin_stabilized/sierra_308.toml"}};
  for (const auto& [name, file] : problems) {
    if (only.empty() || only == name) sixdof::Study(name, file);
  }
  return 0;
}
