#include "cli/fit_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/exit_codes.h"
#include "cli/progress.h"
#include "cli/validators.h"
#include "sixdof/core/error.h"
#include "sixdof/identification/fit.h"
#include "sixdof/identification/write_fit.h"

namespace sixdof::cli {
namespace {

namespace fs = std::filesystem;

std::string Short(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

void ApplyOverrides(const FitCommandOptions& o, FitSpec* spec) {
  if (!o.solver.empty()) {
    if (o.solver != "levenberg_marquardt" && o.solver != "dogleg") {
      throw InputError(InputIssue{"", "--solver", 0, o.solver, "levenberg_marquardt or dogleg"});
    }
    spec->options.solver = o.solver == "dogleg" ? FitSolver::kDogleg : FitSolver::kLevenbergMarquardt;
  }
  if (o.max_iterations >= 0) spec->options.max_iterations = o.max_iterations;
  if (o.threads > 0) spec->options.num_threads = o.threads;
}

void PrintSummary(const FitSpec& spec, const FitSummary& s, const fs::path& out) {
  std::cout << "sixdof fit " << spec.name << ": " << s.termination << " after " << s.iterations
            << " iterations (" << s.solves << (s.solves == 1 ? " solve" : " solves") << "), cost "
            << Short(s.initial_cost) << " -> " << Short(s.final_cost) << ", " << s.observations
            << " observations, reduced chi-square " << Short(s.reduced_chi_square) << "\n";
  for (const ParameterEstimate& p : s.parameters) {
    std::cout << "  " << p.name << " = " << Short(p.estimate);
    if (s.covariance_available) std::cout << " +- " << Short(p.std_error);
    std::cout << (p.at_bound ? "  (at a bound)" : "") << "\n";
  }
  std::cout << "  " << s.sigma_note << "\n  covariance: " << s.covariance_message << "\n";
  std::cout << "  identifiability: " << s.identifiability;
  if (!s.identifiability_warnings.empty()) std::cout << " (" << s.identifiability_warnings.size() << " findings, below)";
  std::cout << "\n";
  std::cout << "sixdof fit: wrote " << out.string()
            << "/{fit.json,residuals.csv,flights/<name>/{trajectory.csv,fitted.toml}}\n";
}

}  // namespace

void SetUpFitCommand(CLI::App& app, FitCommandOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "fit", "Identify aerodynamic coefficients (and initial states) from measured motion: fit "
             "the simulated flights of a fit file to their measurements with Ceres.");
  cmd->add_option("fit_file", options.fit_file, "Fit file (TOML)")->required();
  cmd->add_option("--out", options.out_dir,
                  "Output folder (default: results/<fit name>/, the fit name defaulting to the "
                  "folder of a file named fit.toml)")
      ->check(NonEmpty());
  cmd->add_option("--solver", options.solver, "levenberg_marquardt (default) or dogleg");
  cmd->add_option("--max-iterations", options.max_iterations, "Override [fit] max_iterations")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", options.threads, "Ceres threads (default 1: reproducible bits)")
      ->check(CLI::Range(1, 1024));
  AddVerbosityFlags(cmd, options.quiet, options.verbose);
  AddInputPolicyFlags(cmd, options.input);
}

int RunFitCommand(const FitCommandOptions& options) {
  ApplyInputPolicy(options.input);
  // Ceres' glog lines are silenced by the back-end module (cli/backend_module.cc).
  FitSpec spec = LoadFitFile(options.fit_file);
  ApplyOverrides(options, &spec);
  StatusLine status(VerbosityOf(options.quiet, options.verbose));
  if (!options.quiet) {
    spec.options.log = [&](const std::string& line) { status.Message(line); };
    spec.options.progress = [&](const std::string& line) { status.Update(line); };
  }
  const fs::path out = options.out_dir.empty() ? fs::path("results") / spec.name : fs::path(options.out_dir);
  OutputSet files(out);
  files.Lock();
  const FitSummary summary = Fit(spec);
  status.Finish();
  AddFitFiles(spec, summary, &files);
  files.Commit();
  if (!options.quiet) PrintSummary(spec, summary, out);
  if (!summary.converged) {
    std::cerr << "sixdof fit: not converged: " << summary.termination << ": " << summary.message << "\n";
    if (summary.failed_evaluations > 0) {
      std::cerr << "sixdof fit: " << summary.failed_evaluations << " evaluations failed; the first: "
                << summary.first_failure << "\n";
    }
  }
  if (!summary.covariance_available) std::cerr << "sixdof fit: " << summary.covariance_message << "\n";
  const bool strict = spec.options.strict_identifiability;
  if (!options.quiet || strict) {
    for (const std::string& w : summary.identifiability_warnings) {
      std::cerr << "sixdof fit: " << (strict ? "poorly identified: " : "warning: poorly identified: ") << w << "\n";
    }
  }
  if (summary.termination == "INTERRUPTED") return ExitInterrupted();
  if (strict && summary.identifiability != "identified") return kExitNumericalFailure;
  return summary.converged && summary.covariance_available ? kExitOk : kExitNumericalFailure;
}

}  // namespace sixdof::cli
