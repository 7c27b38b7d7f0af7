#pragma once
// The solver-agnostic design problem: x (design variables in their problem units) ->
// objective, constraint values and their gradients, each from the study evaluator
// (study/evaluator.h): one simulation of the base problem with the variables written in.
//
// Gradients: forward-mode AD through BuildScenario<Jet> + Simulate<Jet> + the metrics
// (variables seeded in passes of kJetSize; with up to four variables one Jet simulation
// gives values and gradient), or central finite differences of Simulate<double> with
// h_i = finite_difference_step * scale_i (one-sided where one side fails).
//
// Robust terms (optimization_spec.h StatisticSpec, with [dispersion]): the N dispersion samples
// (optimization/dispersed_samples.h) are flown at x on the distributor, each with its AD
// gradient, and every statistical term is its statistic (optimization/sample_statistics.h) of
// the samples' values, with gradient sum_s w_s grad m_s summed in sample order. Nominal terms
// come from the undispersed flight at x, as without dispersion. A smoothing width not given is
// set at the first evaluation to 0.05 x the samples' standard deviation at the initial design
// (written back into spec()). A failed sample fails the evaluation.
//
// The solver's view: the design variables, then, with a `max` objective term, its epigraph
// variable t (objective w t, one row m_s - t <= 0 per sample); a `max` constraint is one row
// m_s <= upper per sample; every other constraint one row. num_variables(), the bounds, scales,
// ConstraintLower/Upper/Scale and Evaluation::constraints are in that view; Evaluation::metrics
// and constraint_values are the user's terms (a max term's value is the largest sample).
//
// Failures are statuses, never exceptions: a design the problem's validation rejects, a
// simulation that does not complete (step underflow, step guard, non-finite state, leaving
// the atmosphere model) or a metric that is not finite makes Evaluation::ok false with a
// message; the adapters report it to their solver in its convention (solvers.h) and the
// failure is counted and logged.

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sixdof/core/error.h"
#include "sixdof/optimization/dispersed_samples.h"
#include "sixdof/optimization/optimization_spec.h"
#include "sixdof/study/distributor.h"
#include "sixdof/study/evaluator.h"

namespace sixdof {

struct Evaluation {
  bool ok = false;
  std::string message;  ///< why not ok
  double objective = 0.0;  ///< the minimized function: sum w_k m_k, negated when maximizing
  std::vector<double> metrics;      ///< objective terms' metric values, then constraints'
  std::vector<double> constraints;  ///< the solver's constraint rows (problem units, unscaled):
                                    ///< one per constraint, a max constraint one per sample,
                                    ///< then the epigraph rows m_s - t
  std::vector<double> constraint_values;  ///< per [[constraints]] entry: its metric or statistic
  bool has_gradient = false;
  std::vector<double> objective_gradient;                 ///< d objective / d x_i
  std::vector<std::vector<double>> constraint_gradients;  ///< [j][i] = d g_j / d x_i
};

/// One line of `--check-gradient`: d function / d variable by AD and by central differences.
struct GradientCheckRow {
  std::string function;  ///< "objective" or the constraint's label
  std::string variable;  ///< the variable's path
  double ad = 0.0;
  double fd = 0.0;
  double relative_error = 0.0;  ///< |ad - fd| / max(|ad|, |fd|); 0 when both are 0
  double step = 0.0;            ///< the finite-difference step used (relative to the scale)
  /// |FD(h) - FD(10 h)| of the chosen pair: the differences' own uncertainty (round-off
  /// noise of the double simulation, e.g. ~1e-9 s in an impact time after 10^4 steps)
  double uncertainty = 0.0;
};

class DesignProblem {
 public:
  /// Checks the set-up (every variable used by the problem, the initial design valid, a trim
  /// angle for amplification metrics); throws InputError naming the optimization file.
  explicit DesignProblem(OptimizationSpec spec);

  const OptimizationSpec& spec() const { return spec_; }
  /// The solver's variables: the design variables, then (with a max objective term) its
  /// epigraph variable t; and its constraint rows (see Evaluation::constraints).
  int num_variables() const { return static_cast<int>(spec_.variables.size()) + (epigraph_term_ >= 0 ? 1 : 0); }
  int num_constraints() const { return static_cast<int>(rows_.size()); }
  std::size_t design_size() const { return spec_.variables.size(); }
  /// The design part of a solver point.
  std::vector<double> Design(const std::vector<double>& x) const;
  /// A solver variable's name: the path, or "epigraph t of <metric>".
  std::string VariableName(std::size_t i) const;
  /// Row j's bounds (problem units), scale and label.
  std::optional<double> ConstraintLower(std::size_t j) const;
  std::optional<double> ConstraintUpper(std::size_t j) const;
  double ConstraintScale(std::size_t j) const;
  std::string ConstraintLabel(std::size_t j) const;
  std::vector<double> InitialPoint() const;
  std::vector<double> LowerBounds() const;
  std::vector<double> UpperBounds() const;
  std::vector<double> Scales() const;

  /// Values (and gradient when asked, or always when AD is cheaper that way) at x. Recent
  /// evaluations are cached by x, so the solvers' separate f/g/gradient calls at one point
  /// cost one simulation.
  Evaluation Evaluate(const std::vector<double>& x, bool with_gradient);
  /// Evaluation with gradient by the given method (for --check-gradient and tests).
  Evaluation EvaluateWith(const std::vector<double>& x, GradientMethod method, double step);

  /// The objective as the user states it (sum w_k m_k), from an evaluation.
  double UserObjective(const Evaluation& e) const { return spec_.maximize ? -e.objective : e.objective; }
  /// Largest violation of a constraint bound, in scaled units (metric / scale); 0: feasible.
  double MaxViolation(const Evaluation& e) const;

  /// The base problem with x written in.
  ProblemSpec SpecAt(const std::vector<double>& x) const;

  /// AD against five-point central differences, error O(h^4), of every function. With step
  /// 0 the differences are taken at h_i = 10^-k scale_i, k = 2..7, and each derivative is the
  /// one at the larger of the two consecutive steps that agree best (where truncation and
  /// round-off are both small; chosen without looking at AD); else at h_i = step scale_i.
  std::vector<GradientCheckRow> CheckGradient(const std::vector<double>& x, double step = 0.0);

  long simulations() const { return evaluator_.double_simulations() + evaluator_.jet_simulations(); }
  long jet_simulations() const { return evaluator_.jet_simulations(); }
  /// The study evaluator behind every evaluation (objective terms' metrics, then constraints').
  const Evaluator& evaluator() const { return evaluator_; }
  long failures() const { return failures_; }
  /// Messages of the first failed evaluations (at most 20).
  const std::vector<std::string>& failure_messages() const { return failure_messages_; }
  /// Where the finite-difference evaluations of one variable run (default: serially); the
  /// results are reduced in the same order whatever the executor.
  void set_executor(std::shared_ptr<const Executor> executor) { executor_ = std::move(executor); }
  /// Where the dispersion samples of an evaluation run (default: this thread only). With MPI
  /// every rank must evaluate the same points in the same order (each rank runs the solver).
  void set_distributor(Distributor* distributor) { distributor_ = distributor; }
  /// The dispersion samples (null without [dispersion]).
  const DispersedSamples* samples() const { return samples_.get(); }
  /// Simulations of the dispersion samples so far.
  long sample_simulations() const { return sample_simulations_; }
  /// Called with a one-line message for every failed evaluation.
  void set_failure_log(std::function<void(const std::string&)> log) { failure_log_ = std::move(log); }

 private:
  Evaluation Compute(const std::vector<double>& x, bool with_gradient);
  Evaluation ComputeDouble(const std::vector<double>& x);
  Evaluation ComputeAd(const std::vector<double>& x);
  /// The evaluation of a study point: metrics assembled, gradients combined, failures recorded.
  Evaluation FromPoint(const std::vector<double>& x, const PointResult& point);
  /// The same with the dispersion samples' results (empty without statistical terms).
  Evaluation FromPoints(const std::vector<double>& x, const PointResult& point,
                        const std::vector<PointResult>& samples);
  /// The nominal flight and the samples at x, combined.
  Evaluation EvaluateRobust(const std::vector<double>& x, bool with_gradient);
  /// The smoothing widths not given, from the samples at the initial design.
  void ResolveWidths();
  void CheckTrimAngle(const std::vector<double>& x0, std::vector<InputIssue>* issues) const;
  /// x with x_i + each offset, evaluated (values only) as one batch on the executor.
  std::vector<Evaluation> Perturbed(const std::vector<double>& x, std::size_t i,
                                    const std::vector<double>& offsets);
  /// Central differences, h_i = step * scale_i: (f(h) - f(-h)) / 2h, or with fourth_order
  /// the five-point stencil (error O(h^4)); one-sided where a side fails.
  void AddFiniteDifferences(const std::vector<double>& x, double step, Evaluation* e,
                            bool fourth_order = false);
  /// Fills objective and constraints from the metric values.
  void Assemble(const std::vector<double>& x, Evaluation* e) const;
  /// The solver's constraint rows and the epigraph term (InputError for a max term that is
  /// maximized, or a second one).
  void BuildRows();
  void RecordFailure(const std::vector<double>& x, const std::string& message);

  OptimizationSpec spec_;
  Evaluator evaluator_;  ///< the nominal flight: the nominal terms' metrics
  std::unique_ptr<DispersedSamples> samples_;  ///< the statistical terms' metrics
  /// Per term (objective terms, then constraints): its metric's index in the nominal
  /// evaluator's or the samples' request.
  std::vector<int> slot_;
  std::unique_ptr<Distributor> own_distributor_;
  Distributor* distributor_ = nullptr;
  bool widths_resolved_ = false;
  /// A solver constraint row: constraint j (whole, or sample s of a max constraint), or
  /// (constraint -1) the epigraph row of sample s.
  struct Row {
    int constraint = -1;
    int sample = -1;
  };
  std::vector<Row> rows_;
  int epigraph_term_ = -1;  ///< the objective term whose max is the epigraph variable
  long sample_simulations_ = 0;
  std::shared_ptr<const Executor> executor_ = std::make_shared<SerialExecutor>();
  std::deque<std::pair<std::vector<double>, Evaluation>> cache_;
  long failures_ = 0;
  std::vector<std::string> failure_messages_;
  std::function<void(const std::string&)> failure_log_;
};

}  // namespace sixdof
