// The optimizer against brute force: on a one- and a two-variable problem the optimum matches
// a dense sweep of the same objective (exact peak, no smoothing) within 1 % of each
// variable's range and the sweep's resolution; Ipopt and NLopt LD_SLSQP reach the same
// optimum; AD gradients match central differences on every reference problem; infeasible,
// unbounded and failing set-ups end with a clear status, never a crash.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "sixdof/optimization/design_problem.h"
#include "sixdof/optimization/load_optimization.h"
#include "sixdof/optimization/optimize.h"
#include "support/input_policy.h"
#include "support/reference.h"

namespace sixdof {
namespace {

std::string Path(const std::string& relative) { return (testing::SourceDir() / relative).string(); }

OptimizationSpec Parse(const std::string& text, const std::vector<std::string>& base_overrides = {}) {
  const testing::AllowOutsidePaths absolute_problem_paths;  // the texts name problems/ by absolute path
  return ParseOptimization(text, Path("tests/unit/optimization/test_optimize.toml"), base_overrides);
}

/// The sweep problems fly problems/basic_finner (5 s, 0.5 deg launch disturbance, linear
/// tables) with problem (c)'s fixed-step integrator and 2 ms samples: the peak after 0.3 s has
/// a well-defined local minimum near 1.08 deg of cant.
const std::vector<std::string> kSweepBase = {"integrator.method=rk4", "integrator.step_s=1e-3",
                                             "output.every_s=0.002"};

/// The 5-s Basic Finner flight: the peak of alpha_bar after 0.3 s has a local minimum near
/// 1.08 deg of fin cant, where the spin falls through the pitch frequency at t ~ 3.4 s; launch
/// elevation (second variable) is a weaker, monotone effect.
std::string ResonanceProblem(const std::string& algorithm, bool two_variables, const std::string& smoothing) {
  std::string text = "[optimization]\nproblem = \"" + Path("problems/basic_finner/problem.toml") +
                     "\"\n[solver]\nalgorithm = \"" + algorithm + "\"\n" +
                     "[[variables]]\npath = \"aero.fin_cant_deg\"\ninitial = 1.2\nlower = 1.0\nupper = 1.3\n";
  if (two_variables) {
    text += "[[variables]]\npath = \"initial.flight_path_angle_deg\"\ninitial = 10.0\nlower = 6.0\nupper = 14.0\n";
  }
  text += "[[objective]]\nmetric = \"peak_total_aoa_deg\"\nstart_time_s = 0.3\n";
  if (!smoothing.empty()) text += "smoothing = \"" + smoothing + "\"\n";
  return text;
}

/// Exact objective (no smoothing, values only) on a grid.
struct Sweep {
  std::vector<double> best_x;
  double best_f = HUGE_VAL;
  double resolution = 0.0;  ///< largest change of f to a grid neighbour of the best point
};

Sweep Grid(DesignProblem& exact, const std::vector<std::vector<double>>& axes) {
  Sweep s;
  std::vector<std::size_t> index(axes.size(), 0), best(axes.size(), 0);
  std::map<std::vector<std::size_t>, double> f;
  for (;;) {
    std::vector<double> x;
    for (std::size_t i = 0; i < axes.size(); ++i) x.push_back(axes[i][index[i]]);
    const Evaluation e = exact.Evaluate(x, false);
    EXPECT_TRUE(e.ok) << e.message;
    f[index] = e.objective;
    if (e.objective < s.best_f) {
      s.best_f = e.objective;
      s.best_x = x;
      best = index;
    }
    std::size_t i = 0;
    while (i < axes.size() && ++index[i] == axes[i].size()) index[i++] = 0;
    if (i == axes.size()) break;
  }
  for (std::size_t i = 0; i < axes.size(); ++i) {
    for (int d : {-1, 1}) {
      std::vector<std::size_t> n = best;
      if ((d < 0 && n[i] == 0) || (d > 0 && n[i] + 1 == axes[i].size())) continue;
      n[i] += d;
      s.resolution = std::max(s.resolution, std::abs(f[n] - s.best_f));
    }
  }
  return s;
}

std::vector<double> Linspace(double a, double b, int n) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(a + (b - a) * k / (n - 1));
  return v;
}

/// Coarse grid, then a fine grid of +-1 coarse cell around its best point.
Sweep DenseSweep(DesignProblem& exact, const std::vector<int>& coarse, const std::vector<int>& fine) {
  std::vector<std::vector<double>> axes;
  const auto lo = exact.LowerBounds(), hi = exact.UpperBounds();
  for (std::size_t i = 0; i < lo.size(); ++i) axes.push_back(Linspace(lo[i], hi[i], coarse[i]));
  const Sweep first = Grid(exact, axes);
  for (std::size_t i = 0; i < lo.size(); ++i) {
    const double cell = (hi[i] - lo[i]) / (coarse[i] - 1);
    axes[i] = Linspace(std::max(lo[i], first.best_x[i] - cell), std::min(hi[i], first.best_x[i] + cell), fine[i]);
  }
  return Grid(exact, axes);
}

void ExpectMatchesSweep(bool two_variables) {
  DesignProblem exact(Parse(ResonanceProblem("LN_BOBYQA", two_variables, "none"), kSweepBase));
  const Sweep sweep = two_variables ? DenseSweep(exact, {13, 5}, {13, 9}) : DenseSweep(exact, {31}, {21});
  const auto lo = exact.LowerBounds(), hi = exact.UpperBounds();
  std::vector<double> x_ipopt;
  for (const std::string algorithm : {"ipopt", "LD_SLSQP"}) {
    DesignProblem problem(Parse(ResonanceProblem(algorithm, two_variables, ""), kSweepBase));  // softmax
    const OptimizationResult r = Optimize(problem);
    ASSERT_EQ(r.status, OptimizationStatus::kConverged) << algorithm << ": " << r.message;
    for (std::size_t i = 0; i < lo.size(); ++i) {
      EXPECT_NEAR(r.x[i], sweep.best_x[i], 0.01 * (hi[i] - lo[i])) << algorithm << " variable " << i;
    }
    // The exact peak at the smooth metric's optimum: as good as the sweep, to its resolution.
    const Evaluation at = exact.Evaluate(r.x, false);
    EXPECT_LE(at.objective, sweep.best_f + sweep.resolution) << algorithm;
    std::printf("%s (%d variable%s): x = [", algorithm.c_str(), two_variables ? 2 : 1, two_variables ? "s" : "");
    for (double v : r.x) std::printf(" %.6g", v);
    std::printf(" ], exact peak %.6f deg; sweep x = [", at.objective);
    for (double v : sweep.best_x) std::printf(" %.6g", v);
    std::printf(" ], %.6f deg (resolution %.2g); %ld simulations\n", sweep.best_f, sweep.resolution,
                problem.simulations());
    if (algorithm == "ipopt") {
      x_ipopt = r.x;
    } else {
      for (std::size_t i = 0; i < lo.size(); ++i) EXPECT_NEAR(r.x[i], x_ipopt[i], 1e-3 * (hi[i] - lo[i]));
    }
  }
}

TEST(OptimizerTest, OneVariableOptimumMatchesDenseSweep) { ExpectMatchesSweep(false); }

TEST(OptimizerTest, TwoVariableOptimumMatchesDenseSweep) { ExpectMatchesSweep(true); }

TEST(OptimizerTest, IpoptAndSlsqpReachTheSameOptimumOnProblemA) {
  std::vector<std::vector<double>> optima;
  for (const std::string algorithm : {"ipopt", "LD_SLSQP"}) {
    OptimizationSpec spec = LoadOptimization(Path("problems/optimize/finner_resonance/optimize.toml"), {}, algorithm);
    spec.solver.multistart = 1;
    DesignProblem problem(spec);
    const OptimizationResult r = Optimize(problem);
    ASSERT_EQ(r.status, OptimizationStatus::kConverged) << algorithm << ": " << r.message;
    std::printf("%s: cant %.8f deg, initial spin %.8f rad/s, peak %.6f deg, %ld simulations\n",
                algorithm.c_str(), r.x[0], r.x[1], problem.UserObjective(r.optimum), problem.simulations());
    optima.push_back(r.x);
  }
  EXPECT_NEAR(optima[0][0], optima[1][0], 1e-4 * 2.0);
  EXPECT_NEAR(optima[0][1], optima[1][1], 1e-4 * 100.0);
}

TEST(OptimizerTest, AdGradientsMatchCentralDifferencesOnEveryReferenceProblem) {
  for (const std::string name : {"finner_resonance", "finner_range", "finner_global"}) {
    DesignProblem problem(LoadOptimization(Path("problems/optimize/" + name + "/optimize.toml")));
    const std::vector<GradientCheckRow> rows = problem.CheckGradient(problem.InitialPoint());
    ASSERT_FALSE(rows.empty()) << name;
    const std::vector<double> scale = problem.Scales();
    // Per function, the largest scaled derivative: components far below it are compared in
    // absolute terms against it.
    std::map<std::string, double> largest;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const double s = scale[k % scale.size()];
      largest[rows[k].function] = std::max(largest[rows[k].function], std::abs(rows[k].fd) * s);
    }
    double worst = 0.0, worst_of_norm = 0.0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const GradientCheckRow& r = rows[k];
      const double s = scale[k % scale.size()];
      const double magnitude = std::max(std::abs(r.ad), std::abs(r.fd));
      // The finite differences must be usable (their own spread small) ...
      EXPECT_LE(r.uncertainty, 1e-4 * magnitude + 1e-9 * largest[r.function] / s) << name << " " << r.function;
      // ... and AD must agree with them to 1e-6 relative, or within a few times their spread
      // (their error is about the spread of two noisy estimates, times the truncation of the
      // larger step).
      const double allowed = std::max({1e-6 * magnitude, 5.0 * r.uncertainty, 1e-10 * largest[r.function] / s});
      EXPECT_LE(std::abs(r.ad - r.fd), allowed) << name << ": d " << r.function << " / d " << r.variable;
      if (magnitude * s > 1e-6 * largest[r.function]) worst = std::max(worst, r.relative_error);
      if (largest[r.function] > 0.0) {
        worst_of_norm = std::max(worst_of_norm, std::abs(r.ad - r.fd) * s / largest[r.function]);
      }
    }
    std::printf("%s: AD vs FD, largest relative difference %.2e per derivative, %.2e of the "
                "largest scaled derivative, over %zu derivatives\n",
                name.c_str(), worst, worst_of_norm, rows.size());
  }
}

/// A cheap base: a drag sphere, 1 s of flight.
std::string SphereBase(const std::string& extra, double drag = 0.1,
                       const std::string& integrator = "method = \"rk4\"\nstep_s = 0.01\n") {
  return "[base.vehicle]\nmass_kg = 14.59\ninertia_x_kgm2 = 4.88\ninertia_y_kgm2 = 4.88\n"
         "inertia_z_kgm2 = 4.88\n[base.aero]\nreference_area_m2 = 0.0182\ndrag_coefficient = " +
         std::to_string(drag) +
         "\n[base.initial]\naltitude_m = 1000.0\nvelocity_east_mps = 100.0\n"
         "[base.integrator]\n" + integrator + "[base.termination]\ntime_s = 1.0\n" + extra;
}

TEST(OptimizerTest, InfeasibleSetUpIsReported) {
  for (const std::string algorithm : {"ipopt", "LD_SLSQP", "LN_COBYLA"}) {
    const std::string text = "[optimization]\nname = \"infeasible\"\n[solver]\nalgorithm = \"" + algorithm +
                             "\"\nmax_iterations = 40\n" + SphereBase("") +
                             "[[variables]]\npath = \"initial.velocity_east_mps\"\nlower = 50.0\nupper = 200.0\n"
                             "[[objective]]\nmetric = \"flight_time_s\"\n"
                             "[[constraints]]\nmetric = \"range_m\"\nlower = 1e6\nscale = 1e3\n";
    DesignProblem problem(Parse(text));
    const OptimizationResult r = Optimize(problem);
    if (algorithm == "LN_COBYLA") {
      // COBYLA spends its 40 evaluations: a limit, not a proof of infeasibility; the message
      // says the constraints were still violated (issue #14 item 8).
      EXPECT_EQ(r.status, OptimizationStatus::kMaxIterations) << r.message;
      EXPECT_NE(r.message.find("still violated"), std::string::npos) << r.message;
      continue;
    }
    EXPECT_EQ(r.status, OptimizationStatus::kInfeasible) << algorithm << ": " << r.message;
    EXPECT_NE(r.message.find("violated"), std::string::npos) << r.message;
  }
}

TEST(OptimizerTest, UnboundedSetUpIsReported) {
  // Maximize the final eastward ECI coordinate with an unbounded launch speed, no drag, no
  // gravity: the objective grows without bound.
  for (const std::string algorithm : {"ipopt", "LD_SLSQP"}) {
    const std::string text =
        "[optimization]\nname = \"unbounded\"\nsense = \"maximize\"\n[solver]\nalgorithm = \"" + algorithm +
        "\"\nmax_iterations = 60\n" +
        SphereBase("[base.earth]\nmodel = \"sphere\"\ngravity = \"none\"\nrotation = false\n"
                   "[base.atmosphere]\nmodel = \"constant\"\n", 0.0) +
        "[[variables]]\npath = \"initial.velocity_east_mps\"\nlower = 10.0\n"
        "[[objective]]\nmetric = \"final:position_eci_y_m\"\n";
    DesignProblem problem(Parse(text));
    const OptimizationResult r = Optimize(problem);
    EXPECT_EQ(r.status, OptimizationStatus::kUnbounded) << algorithm << ": " << r.message << " x = " << r.x[0];
  }
}

TEST(OptimizerTest, FailingSimulationsAreReportedNotThrown) {
  // Maximize the final spin of an undamped spinning sphere: DOPRI5 needs more steps the
  // faster the body spins, and above ~1000 rad/s it hits the problem's step guard
  // (max_steps = 300), a simulation status that the solvers must take in their convention.
  for (const std::string algorithm : {"ipopt", "LD_SLSQP", "LN_COBYLA"}) {
    const std::string text =
        "[optimization]\nsense = \"maximize\"\n[solver]\nalgorithm = \"" + algorithm +
        "\"\nmax_iterations = 10\n" +
        SphereBase("", 0.1, "method = \"dopri5\"\nrelative_tolerance = 1e-8\nabsolute_tolerance = 1e-8\nmax_steps = 300\n") +
        "[[variables]]\npath = \"initial.p_radps\"\ninitial = 10.0\nlower = 0.0\nupper = 3000.0\n"
        "[[objective]]\nmetric = \"final_spin_radps\"\n";
    DesignProblem problem(Parse(text));
    std::vector<std::string> log;
    problem.set_failure_log([&](const std::string& m) { log.push_back(m); });
    OptimizationResult r;
    EXPECT_NO_THROW(r = Optimize(problem)) << algorithm;
    EXPECT_GT(problem.failures(), 0) << algorithm;
    ASSERT_FALSE(log.empty()) << algorithm;
    EXPECT_NE(log.front().find("max_steps"), std::string::npos) << log.front();
    EXPECT_TRUE(r.optimum.ok) << algorithm << ": the answer must be a design that flies";
    if (algorithm == "LD_SLSQP") EXPECT_EQ(r.status, OptimizationStatus::kSimulationFailed) << r.message;
    std::printf("%s: %s (%s), %ld failed evaluations, spin %.1f rad/s\n", algorithm.c_str(), ToString(r.status),
                r.message.c_str(), problem.failures(), r.x[0]);
  }
}

TEST(OptimizerTest, MultistartDrawsAreTheDocumentedUniforms) {
  DesignProblem problem(Parse(ResonanceProblem("ipopt", true, "")));
  const auto points = MultistartPoints(problem, 3, 42);
  ASSERT_EQ(points.size(), 2u);
  std::mt19937_64 rng(42);
  for (const auto& x : points) {
    const double u0 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    const double u1 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    EXPECT_EQ(x[0], 1.0 + u0 * 0.3);
    EXPECT_EQ(x[1], 6.0 + u1 * 8.0);
  }
}

}  // namespace
}  // namespace sixdof
