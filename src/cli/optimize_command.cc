#include "cli/optimize_command.h"

#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/default_threads.h"
#include "cli/exit_codes.h"
#include "cli/gnuplot_runner.h"
#include "cli/plot_optimization.h"
#include "cli/progress.h"
#include "cli/validators.h"
#include "sixdof/core/error.h"
#include "sixdof/core/output_set.h"
#include "sixdof/optimization/design_problem.h"
#include "sixdof/optimization/load_optimization.h"
#include "sixdof/optimization/optimize.h"
#include "sixdof/optimization/robust_validation.h"
#include "sixdof/optimization/write_optimization.h"

namespace sixdof::cli {
namespace {

std::string Fixed(double v, int digits = 6) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

std::filesystem::path DefaultOut(const std::string& file) {
  const std::filesystem::path path(file);
  std::string stem = path.stem().string();
  // problems/optimize/<name>/optimize.toml -> results/<name>/
  if (stem == "optimize" && !path.parent_path().filename().empty()) {
    stem = std::filesystem::absolute(path).parent_path().filename().string();
  }
  return std::filesystem::path("results") / stem;
}

void ApplyOverrides(const OptimizeOptions& o, OptimizationSpec& spec) {
  if (!o.gradient.empty()) {
    if (o.gradient != "ad" && o.gradient != "central_difference") {
      throw InputError(InputIssue{"", "--gradient", 0, o.gradient, "ad or central_difference"});
    }
    spec.solver.gradient = o.gradient == "ad" ? GradientMethod::kAutomatic : GradientMethod::kCentralDifference;
  }
  if (!o.polish.empty()) {
    const std::string polish = o.polish == "none" ? "" : o.polish;
    if (!polish.empty() && (!IsKnownAlgorithm(polish) || IsGlobalAlgorithm(polish))) {
      throw InputError(InputIssue{"", "--polish", 0, o.polish,
                                  "none or a local algorithm: ipopt, LD_SLSQP, LD_MMA, LN_COBYLA, LN_BOBYQA"});
    }
    spec.solver.polish = polish;
    SetAlgorithm(spec, spec.solver.algorithm);  // the default smoothing follows the solvers
  }
  if (o.multistart > 0) spec.solver.multistart = o.multistart;
  if (o.seed >= 0) spec.solver.seed = static_cast<std::uint64_t>(o.seed);
  if (o.max_iterations >= 0) spec.solver.max_iterations = o.max_iterations;
  for (const auto& [flag, value, member] : {std::tuple{"--samples", o.samples, &DispersionSpec::samples},
                                            std::tuple{"--validation-samples", o.validation_samples,
                                                       &DispersionSpec::validation_samples}}) {
    if (value < 0) continue;
    if (!spec.dispersion.enabled()) {
      throw InputError(InputIssue{spec.source_file, flag, 0, std::to_string(value),
                                  "an optimization file with a [dispersion] table"});
    }
    spec.dispersion.*member = value;
  }
  if (spec.solver.multistart > 1) {
    for (const DesignVariableSpec& v : spec.variables) {
      if (!std::isfinite(v.lower) || !std::isfinite(v.upper)) {
        throw InputError(InputIssue{spec.source_file, "--multistart", v.line, v.path,
                                    "finite lower and upper bounds on every variable (the "
                                    "starts are drawn within them)"});
      }
    }
  }
}

std::string IterationLine(const DesignProblem& p, const IterationRecord& r) {
  std::string line = "optimize: ";
  if (p.spec().solver.multistart > 1) line += "start " + std::to_string(r.start) + " ";
  line += "iter " + std::to_string(r.iteration) + "  objective " + Fixed(r.objective, 8);
  if (!r.constraints.empty()) line += "  violation " + Fixed(r.max_violation, 3);
  if (std::isfinite(r.gradient_norm)) line += "  |grad| " + Fixed(r.gradient_norm, 3);
  line += "  x = [";
  for (std::size_t i = 0; i < r.x.size(); ++i) line += (i > 0 ? ", " : "") + Fixed(r.x[i], 7);
  return line + "]  sims " + std::to_string(r.simulations);
}

int CheckGradient(DesignProblem& problem, double step) {
  const std::vector<double> x0 = problem.InitialPoint();
  const std::vector<GradientCheckRow> rows = problem.CheckGradient(x0, step);
  if (rows.empty()) {
    std::cerr << "sixdof optimize: the evaluation at the initial point failed: "
              << (problem.failure_messages().empty() ? "" : problem.failure_messages().back()) << "\n";
    return kExitNumericalFailure;
  }
  std::printf("gradient check at the initial point: AD vs five-point central differences (step h "
              "relative to the variable's scale%s)\n",
              step > 0.0 ? "" : "; h = 1e-2 ... 1e-7: the larger step of the most consistent pair");
  std::printf("%-28s %-28s %22s %22s %9s %6s %10s\n", "function", "variable", "AD", "central FD",
              "FD +-", "h", "rel. diff");
  double worst = 0.0;
  for (const GradientCheckRow& r : rows) {
    std::printf("%-28s %-28s %22.14e %22.14e %9.1e %6.0e %10.2e\n", r.function.c_str(),
                r.variable.c_str(), r.ad, r.fd, r.uncertainty, r.step, r.relative_error);
    worst = std::max(worst, r.relative_error);
  }
  std::printf("largest relative difference: %.2e (%ld simulations)\n", worst, problem.simulations());
  return kExitOk;
}

/// The robust design's validation: the nominal counterpart solved from the same start, then
/// both optima (or the one optimum of a problem with only nominal terms) on the M samples.
RobustValidation Validate(const DesignProblem& problem, const OptimizationResult& result,
                          Distributor& distributor, bool quiet) {
  std::vector<std::pair<std::string, std::vector<double>>> designs = {
      {problem.spec().IsRobust() ? "robust" : "optimum", problem.Design(result.x)}};
  if (problem.spec().IsRobust()) {
    DesignProblem nominal(NominalCounterpart(problem.spec()));
    const OptimizationResult r = Optimize(nominal, {});
    if (!quiet) {
      std::cerr << "optimize: the nominal counterpart (statistics replaced by the undispersed flight): "
                << ToString(r.status) << ", x = [";
      for (std::size_t i = 0; i < r.x.size(); ++i) std::cerr << (i > 0 ? ", " : "") << Fixed(r.x[i], 7);
      std::cerr << "]\n";
    }
    designs.emplace_back("nominal", nominal.Design(r.x));
  }
  if (!quiet) {
    std::cerr << "optimize: validating on " << problem.spec().dispersion.validation_samples.value_or(0)
              << " independent samples (seed " << problem.spec().dispersion.validation_seed.value_or(0) << ")\n";
  }
  return ValidateDesigns(problem.spec(), designs, distributor);
}

void PrintValidation(const RobustValidation& v) {
  std::cout << "  validation on " << v.samples << " independent samples (P50 / P95 / P99, 95 % interval of P95):\n";
  for (std::size_t m = 0; m < v.metrics.size(); ++m) {
    for (const ValidatedDesign& d : v.designs) {
      const SampleSummary& s = d.summaries[m];
      std::cout << "    " << v.metrics[m].name << " " << d.name << ": " << Fixed(s.percentiles[2].value, 4) << " / "
                << Fixed(s.percentiles[3].value, 4) << " [" << Fixed(s.percentiles[3].lower, 4) << ", "
                << Fixed(s.percentiles[3].upper, 4) << "] / " << Fixed(s.percentiles[4].value, 4);
      if (d.failures > 0) std::cout << "  (" << d.failures << " failed)";
      std::cout << "\n";
    }
  }
}

/// The printed summary: status, before/after of every term, the optimum, the validation.
void PrintSummary(const DesignProblem& problem, const OptimizationResult& result, const OptimizationReport& report,
                  double wall, const std::filesystem::path& out, const RobustValidation* validation,
                  bool plots) {
  const OptimizationSpec& spec = problem.spec();
  const FlightReport& before = report.before;
  const FlightReport& after = report.after;
  const std::vector<double>& exact_before = report.exact_before;
  const std::vector<double>& exact_after = report.exact_after;
  std::cout << "sixdof optimize: " << ToString(result.status) << " (" << result.message << ")\n"
            << "  solver " << result.solver << ", " << result.iterations << " iterations, "
            << result.simulations << " simulations, " << Fixed(result.wall_time_s, 3)
            << " s in the solver, " << Fixed(wall, 3) << " s in all\n";
  if (result.initial.ok && result.optimum.ok) {
    std::cout << "  objective " << Fixed(problem.UserObjective(result.initial)) << " -> "
              << Fixed(problem.UserObjective(result.optimum)) << "\n";
  }
  const OptimizationSpec& solved = problem.spec();  // with the resolved smoothing widths
  for (std::size_t k = 0; k < exact_before.size(); ++k) {
    const bool term = k < solved.objective.size();
    const MetricSpec& m = term ? solved.objective[k].metric : solved.constraints[k - solved.objective.size()].metric;
    const StatisticSpec& statistic =
        term ? solved.objective[k].statistic : solved.constraints[k - solved.objective.size()].statistic;
    std::cout << "  " << (term ? "objective term " : "constraint ")
              << (term ? statistic.Label(m.name) : solved.constraints[k - solved.objective.size()].Label()) << ": ";
    if (statistic.IsNominal()) {
      std::cout << Fixed(exact_before[k]) << " -> " << Fixed(exact_after[k]) << " (exact)\n";
    } else if (result.initial.ok && result.optimum.ok) {
      std::cout << Fixed(result.initial.metrics[k]) << " -> " << Fixed(result.optimum.metrics[k]) << " ("
                << problem.samples()->size() << " samples; the nominal flight's " << m.name << " "
                << Fixed(exact_before[k]) << " -> " << Fixed(exact_after[k]) << ")\n";
    }
  }
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    const std::string bound = BoundReached(spec.variables[i], result.x[i]);
    std::cout << "  " << spec.variables[i].path << " = " << Fixed(result.x[i], 8) << "  (initial "
              << Fixed(spec.variables[i].initial) << (bound.empty() ? "" : "; at the " + bound + " bound")
              << ")\n";
  }
  if (before.ok && after.ok) {
    std::cout << "  peak total angle of attack " << Fixed(before.peak_total_aoa_deg, 4) << " deg -> "
              << Fixed(after.peak_total_aoa_deg, 4) << " deg";
    if (before.peak_amplification && after.peak_amplification) {
      std::cout << "; resonance amplification " << Fixed(*before.peak_amplification, 4) << " -> "
                << Fixed(*after.peak_amplification, 4);
    }
    std::cout << "\n";
  }
  std::cout << "  results: " << out.string()
            << "/{optimization.json,optimization.csv,optimum.toml,trajectory.csv,summary.json}\n";
  if (plots)
    std::cout << "  plots:   " << (out / "plots").string() << "/{total_aoa,convergence"
              << (validation ? ",validation" : "") << ",trajectory,speed,spin}.{png,svg}\n";
  if (validation) PrintValidation(*validation);
}

}  // namespace

void SetUpOptimizeCommand(CLI::App& app, OptimizeOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "optimize", "Optimize design variables of a problem (fin cant, spin, launch conditions, "
                  "aerodynamic and mass parameters) against trajectory metrics such as the peak "
                  "total angle of attack through roll resonance.");
  cmd->add_option("file", options.file, "Optimization file (TOML), e.g. problems/optimize/finner_resonance/optimize.toml")
      ->required();
  cmd->add_option("--out", options.out_dir,
                  "Output folder (default: results/<name>/, <name> the optimization file's stem, "
                  "or its folder for optimize.toml)")
      ->check(NonEmpty());
  cmd->add_option("--algorithm", options.algorithm,
                  "Solver: ipopt, LD_SLSQP, LD_MMA, LN_COBYLA, LN_BOBYQA, GN_DIRECT_L, GN_ISRES "
                  "(default: the file's [solver] algorithm)");
  cmd->add_option("--polish", options.polish,
                  "Local algorithm run from the result of a global one, or none (default: the "
                  "file's [solver] polish)");
  cmd->add_option("--gradient", options.gradient, "ad (default) or central_difference");
  cmd->add_flag("--check-gradient", options.check_gradient,
                "Print AD and central finite-difference derivatives of the objective and every "
                "constraint per variable at the initial point, then stop");
  cmd->add_option("--fd-step", options.fd_step,
                  "Step of --check-gradient's central differences, relative to each variable's "
                  "scale (default: 1e-2 ... 1e-7, the larger step of the most consistent pair)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--multistart", options.multistart, "Number of starts (seeded random points)")
      ->check(CLI::Range(1, 1'000'000));
  cmd->add_option("--seed", options.seed, "Seed of the multistart draws")->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-iterations", options.max_iterations, "Iteration limit")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--samples", options.samples, "[dispersion] samples N (default: the file's)")
      ->check(CLI::Range(2L, 1'000'000L));
  cmd->add_option("--validation-samples", options.validation_samples,
                  "[dispersion] validation_samples M, 0: no validation (default: the file's)")
      ->check(CLI::Range(0L, 1'000'000'000L));
  cmd->add_option("--threads", options.threads,
                  "Threads flying a robust design's dispersion samples (default: every core; the "
                  "result is the same bit for bit)")
      ->check(CLI::Range(1, 1024));
  AddBaseSetOption(cmd, options.set_overrides);
  cmd->add_flag("--no-plots", options.no_plots, "Do not run gnuplot (sixdof plot DIR draws them later)");
  AddVerbosityFlags(cmd, options.quiet, options.verbose);
  AddInputPolicyFlags(cmd, options.input);
}

namespace {

/// The optimization file as the options say, and its problem; std::nullopt (after printing the
/// error on the coordinator only) when the input is bad: every rank reads the same files and
/// fails alike.
std::optional<OptimizationSpec> LoadSpec(const OptimizeOptions& options, bool coordinator) {
  try {
    OptimizationSpec spec = LoadOptimization(options.file, options.set_overrides, options.algorithm);
    ApplyOverrides(options, spec);
    return spec;
  } catch (const InputError& e) {
    if (coordinator) throw;
    return std::nullopt;
  }
}

}  // namespace

int RunOptimizeCommand(const OptimizeOptions& options) {
  ApplyInputPolicy(options.input);
  const auto clock_start = std::chrono::steady_clock::now();
  // A robust design's samples run on the threads of every rank an MPI launcher started: each
  // rank reads the files and runs the solver through the same evaluations (the samples' results
  // are broadcast), the coordinator alone prints and writes.
  const std::unique_ptr<Distributor> distributor =
      MakeDistributor(options.threads > 0 ? options.threads : DefaultThreads());
  const bool coordinator = distributor->is_coordinator();
  if (distributor->ranks() > 1)  // a stop at a safe point would differ between the ranks
    std::signal(SIGINT, SIG_DFL), std::signal(SIGTERM, SIG_DFL);
  std::optional<OptimizationSpec> loaded = LoadSpec(options, coordinator);
  if (!loaded) return kExitInputError;
  const OptimizationSpec& spec = *loaded;
  std::optional<DesignProblem> built;
  try {
    built.emplace(spec);
  } catch (const InputError&) {
    if (coordinator) throw;
    return kExitInputError;
  }
  DesignProblem& problem = *built;
  problem.set_distributor(distributor.get());
  if (options.check_gradient) {
    if (!coordinator) {  // the same evaluations as the coordinator's, which prints
      return problem.CheckGradient(problem.InitialPoint(), options.fd_step).empty() ? kExitNumericalFailure : kExitOk;
    }
    return CheckGradient(problem, options.fd_step);
  }
  const bool quiet = options.quiet || !coordinator;
  StatusLine status(VerbosityOf(quiet, options.verbose));
  if (!quiet) problem.set_failure_log([&](const std::string& m) { status.Message("optimize: " + m); });
  const std::filesystem::path out = options.out_dir.empty() ? DefaultOut(options.file)
                                                            : std::filesystem::path(options.out_dir);
  std::optional<OutputSet> files;
  int code = kExitOk;
  if (coordinator) {
    try {
      files.emplace(out);
      files->Lock();
    } catch (const OutputFolderError& e) {
      std::cerr << "sixdof: output folder: " << e.what() << "\n";
      code = kExitInputError;
    }
  }
  if (distributor->BroadcastInt(code) != kExitOk) return kExitInputError;
  OptimizeCallbacks callbacks;
  if (!quiet) callbacks.on_iteration = [&](const IterationRecord& r) { status.Update(IterationLine(problem, r)); };
  const OptimizationResult result = Optimize(problem, callbacks);
  status.Finish();
  std::optional<RobustValidation> validation;
  if (spec.dispersion.enabled() && spec.dispersion.validation_samples.value_or(0) > 0 &&
      result.status != OptimizationStatus::kInterrupted && result.x.size() == static_cast<std::size_t>(problem.num_variables())) {
    validation = Validate(problem, result, *distributor, quiet);
  }
  code = result.status == OptimizationStatus::kInterrupted ? ExitInterrupted()
         : result.status == OptimizationStatus::kConverged ? kExitOk
                                                            : kExitNumericalFailure;
  if (!coordinator) return distributor->BroadcastInt(code);
  std::exception_ptr failure;  // every rank waits for the coordinator's code, also on a failure
  try {
    const OptimizationReport report = AddOptimizationFiles(problem, result, &*files, validation ? &*validation : nullptr);
    files->Commit();
    const bool plots =
        !options.no_plots &&
        DrawPlotsAfter("optimize", [&] { return RunOptimizationPlots(out, "", "gnuplot", /*quiet=*/true); },
                       options.quiet) == kExitOk;
    if (!options.quiet) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
      PrintSummary(problem, result, report, wall, out, validation ? &*validation : nullptr, plots);
    }
  } catch (...) {
    failure = std::current_exception();
    code = kExitFailure;
  }
  distributor->BroadcastInt(code);
  if (failure) std::rethrow_exception(failure);
  return code;
}

}  // namespace sixdof::cli
