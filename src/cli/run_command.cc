#include "cli/run_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>

#include "cli/exit_codes.h"
#include "cli/validators.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/study/run_problem.h"

namespace sixdof::cli {

namespace {

/// One line per resonance event: when, how fast, predicted and simulated amplification.
void PrintResonanceEvents(const ResonanceReport& report) {
  if (report.events.empty()) {
    bool defined = false;
    for (const ResonanceRow& r : report.rows) defined = defined || std::isfinite(r[kResSpinRatio]);
    if (defined)
      std::cout << "resonance: the spin ratio stays outside [" << report.band.low << ", "
                << report.band.high << "]\n";
    else
      std::cout << "resonance: none possible (no statically stable sample: C_m_alpha >= 0 or "
                   "no airspeed, so there is no pitch frequency to meet)\n";
    return;
  }
  for (const ResonanceEvent& e : report.events) {
    std::cout << "resonance: " << ToString(e.kind) << " at t = " << e.time_s
              << " s (Mach " << e.mach << ", sigma " << e.spin_ratio << "), dwell "
              << e.dwell_time_s << " s, kappa " << e.kappa << "; amplification predicted "
              << e.passage_amplification << " (steady " << e.steady_amplification
              << "), simulated " << e.simulated_amplification << " (peak alpha_bar "
              << e.peak_total_aoa_deg << " deg at " << e.peak_time_s << " s)\n";
  }
}

}  // namespace

void SetUpRunCommand(CLI::App& app, RunCommandOptions& options) {
  CLI::App* run = app.add_subcommand(
      "run", "Simulate one trajectory from a problem file and write trajectory.csv, "
             "summary.json and problem.resolved.toml.");
  run->add_option("problem", options.problem_file, "Problem file (TOML)")->required();
  run->add_option("--out", options.out_dir,
                  "Output folder (default: results/<problem file stem>/)")
      ->check(NonEmpty());
  run->add_option("--set", options.set_overrides,
                  "Override a problem scalar by its dotted TOML path, e.g. "
                  "--set initial.velocity_east_mps=300 (repeatable)")
      ->take_last()
      ->allow_extra_args(false);
  run->add_flag("--resonance", options.resonance,
                "Also write resonance.csv (linear theory along the trajectory) and the "
                "resonance crossings in summary.json (as [analysis] resonance = true)");
  run->add_flag("--quiet", options.quiet, "Print nothing but errors");
  AddInputPolicyFlags(run, options.input);
}

int RunRunCommand(const RunCommandOptions& options) {
  ApplyInputPolicy(options.input);
  ProblemSpec spec = LoadProblem(options.problem_file, options.set_overrides);
  ValidateProblem(spec);
  const std::filesystem::path out =
      options.out_dir.empty()
          ? std::filesystem::path("results") / std::filesystem::path(options.problem_file).stem()
          : std::filesystem::path(options.out_dir);
  sixdof::RunOptions run_options;
  run_options.resonance = options.resonance || spec.analysis.resonance;
  run_options.stop_on_interrupt = true;
  Scenario<double> scenario = PrepareRun(spec, run_options);
  OutputSet files(out);
  files.Lock();
  const RunResult run = RunScenario(std::move(scenario), run_options);
  if (InterruptRequested()) {
    std::cerr << "sixdof run: interrupted (signal " << InterruptSignal() << "); nothing written\n";
    return ExitInterrupted();
  }
  AddRunFiles(spec, run, &files);
  files.Commit();

  const SimulationResult<double>& result = run.result;
  if (!options.quiet) {
    std::cout << "sixdof run: " << ToString(result.status) << " (" << ToString(result.reason)
              << ") at t = " << result.final_sample().time_s << " s after "
              << result.stats.steps << " steps; wrote " << out.string()
              << (run.resonance ? "/{trajectory.csv,resonance.csv,summary.json,problem.resolved.toml}\n"
                                : "/{trajectory.csv,summary.json,problem.resolved.toml}\n");
    if (run.resonance) PrintResonanceEvents(*run.resonance);
  }
  if (!result.ok()) {
    std::cerr << "sixdof run: simulation stopped: " << ToString(result.status) << ": "
              << result.message << "\n";
    return kExitNumericalFailure;
  }
  return kExitOk;
}

}  // namespace sixdof::cli
