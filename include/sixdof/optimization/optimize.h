#pragma once
// Running a solver on a DesignProblem: Ipopt (interior point, exact first derivatives,
// limited-memory Hessian) or NLopt (LD_SLSQP, LD_MMA, LN_COBYLA, LN_BOBYQA, GN_DIRECT_L,
// GN_ISRES), optional multistart from seeded random points and an optional local polish
// after a global algorithm.
//
// The solvers see scaled variables z_i = x_i / scale_i and scaled constraints g_j / scale_j.
// A failed evaluation (DesignProblem) is reported in each solver's convention:
//   Ipopt                 eval_* returns false: in the line search Ipopt cuts the step back;
//                         at the starting point it stops (status simulation_failed).
//   NLopt, gradient-based (LD_*)  the callback throws nlopt::forced_stop: the run ends with
//                         status simulation_failed at the best point evaluated so far (a
//                         "large value" would come with no usable gradient).
//   NLopt, derivative-free and global  the objective returns kFailurePenalty (1e30) and each
//                         constraint kFailurePenalty (violated): the point loses every
//                         comparison and the search moves on.
// NLopt algorithms that do not take the file's constraints (LN_BOBYQA and GN_DIRECT_L: none;
// LD_MMA: no equalities) run inside NLopt's augmented Lagrangian (AUGLAG / AUGLAG_EQ) with
// the chosen algorithm as the subsidiary one; `solver` in the result says so.
//
// Multistart (solver.multistart = N > 1): start 0 is the file's initial point; start k >= 1
// draws x_i = lower_i + u (upper_i - lower_i), variables in order, with u = (r >> 11) 2^-53
// and r the next output of std::mt19937_64(solver.seed) (a uniform double in [0, 1) that is
// the same on every platform). The best feasible result wins (then the least violation).

#include <functional>
#include <string>
#include <vector>

#include "sixdof/optimization/design_problem.h"

namespace sixdof {

inline constexpr double kFailurePenalty = 1e30;

enum class OptimizationStatus {
  kConverged,        ///< the solver's convergence test (global: its evaluation budget) passed
  kMaxIterations,    ///< iteration, evaluation or time limit before convergence
  kInfeasible,       ///< no point satisfying the constraints was found
  kUnbounded,        ///< the objective decreases without bound (iterates diverge)
  kSimulationFailed, ///< an evaluation failed where the solver cannot recover
  kSolverError,      ///< the solver stopped for another reason (see message)
  kInterrupted,      ///< SIGINT/SIGTERM (core/interrupt.h): the best point so far
};

const char* ToString(OptimizationStatus status);

/// One row of optimization.csv: an accepted iterate (Ipopt) or an evaluation (NLopt, which
/// has no iteration callback).
struct IterationRecord {
  int start = 0;
  int iteration = 0;
  double objective = 0.0;             ///< as the user states it (sum w_k m_k)
  std::vector<double> constraints;    ///< metric values
  double max_violation = 0.0;         ///< scaled
  std::vector<double> x;
  double gradient_norm = 0.0;         ///< |d objective / d z|_2 in scaled variables; NaN if none
  long simulations = 0;               ///< so far
};

/// The outcome of one start (and its polish).
struct StartResult {
  int start = 0;
  std::string solver;
  OptimizationStatus status = OptimizationStatus::kSolverError;
  std::string message;
  std::vector<double> x0;
  std::vector<double> x;
  Evaluation at_x;
  int iterations = 0;
};

struct OptimizationResult {
  OptimizationStatus status = OptimizationStatus::kSolverError;
  std::string message;
  std::string solver;       ///< e.g. "Ipopt 3.11 (limited-memory Hessian)", "NLopt LD_SLSQP"
  int best_start = 0;
  std::vector<double> x;    ///< the optimum (problem units)
  Evaluation optimum;       ///< values at x (with gradient when the solver uses one)
  Evaluation initial;       ///< values at the file's initial point
  int iterations = 0;       ///< summed over starts
  long simulations = 0;
  double wall_time_s = 0.0;
  std::vector<IterationRecord> history;
  std::vector<StartResult> starts;
};

struct OptimizeCallbacks {
  std::function<void(const IterationRecord&)> on_iteration;  ///< progress lines
};

/// Runs the file's solver (and polish, and starts). Solver options the solver rejects are an
/// InputError (naming the file, line and option); everything else is a status.
OptimizationResult Optimize(DesignProblem& problem, const OptimizeCallbacks& callbacks = {});

/// The k-th multistart point (k >= 1) as documented above.
std::vector<std::vector<double>> MultistartPoints(const DesignProblem& problem, int count,
                                                  std::uint64_t seed);

}  // namespace sixdof
