#include "cli/run_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/exit_codes.h"
#include "cli/progress.h"
#include "cli/validators.h"
#include "sixdof/core/error.h"
#include "sixdof/input/nearest_name.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/simulation/flight_summary.h"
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

/// --columns: OutputColumn indices, time_s first (named or not), the others in the order
/// given; empty without the flag. InputError naming every unknown or repeated column.
std::vector<int> SelectColumns(const std::vector<std::string>& names) {
  if (names.empty()) return {};
  const auto& known = OutputColumnNames();
  const std::vector<std::string_view> candidates(known.begin(), known.end());
  std::vector<int> columns = {kColTime};
  std::vector<InputIssue> issues;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    const int c = FindOutputColumn(name);
    if (c < 0) {
      std::string expected = "a trajectory.csv column";
      if (const auto near = NearestName(name, candidates)) {
        expected += "; did you mean " + std::string(*near) + "?";
      } else {
        expected += ": one of";
        for (std::string_view k : known) expected += " " + std::string(k);
      }
      issues.push_back({"", "--columns", 0, name, expected});
    } else if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(i), name) !=
               names.begin() + static_cast<std::ptrdiff_t>(i)) {
      issues.push_back({"", "--columns", 0, name, "each column once"});
    } else if (c != kColTime) {
      columns.push_back(c);
    }
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  return columns;
}

/// "apogee 1234.5 m at t = 20.3 s, impact 5678.9 m downrange, -1.2 m crossrange, flight time
/// 67.97 s" (over the output samples, as summary.json).
std::string FlightLine(const FlightSummary& f) {
  std::ostringstream line;
  line << std::fixed << std::setprecision(1) << "apogee " << f.apogee[kColAltitude] << " m at t = "
       << std::setprecision(2) << f.apogee[kColTime] << " s, impact " << std::setprecision(1)
       << f.impact[kColDownrange] << " m downrange, " << f.impact[kColCrossrange]
       << " m crossrange, flight time " << std::setprecision(2) << f.flight_time_s << " s";
  return line.str();
}

/// The progress of a long run on `status`: "sixdof run: t = 12.50 s of 30 s (42 %), 5231 steps".
std::function<void(double, long)> RunProgress(const Scenario<double>& scenario, StatusLine* status) {
  const double t0 = scenario.initial_time_s, t_end = scenario.termination.time_s;
  return [status, t0, t_end](double t_s, long steps) {
    char line[160];
    std::snprintf(line, sizeof line, "sixdof run: t = %.2f s of %.6g s (%.0f %%), %ld steps", t_s,
                  t_end, 100.0 * (t_s - t0) / (t_end - t0), steps);
    status->Update(line);
  };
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
  run->add_option("--columns", options.columns,
                  "Write only these trajectory.csv columns, comma-separated, in this order "
                  "(time_s always first, whether named or not)")
      ->delimiter(',');
  run->add_flag("--resonance", options.resonance,
                "Also write resonance.csv (linear theory along the trajectory) and the "
                "resonance crossings in summary.json (as [analysis] resonance = true)");
  AddVerbosityFlags(run, options.quiet, options.verbose);
  AddInputPolicyFlags(run, options.input);
}

int RunRunCommand(const RunCommandOptions& options) {
  ApplyInputPolicy(options.input);
  ProblemSpec spec = LoadProblem(options.problem_file, options.set_overrides);
  ValidateProblem(spec);
  const std::vector<int> columns = SelectColumns(options.columns);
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
  StatusLine status(VerbosityOf(options.quiet, options.verbose));
  scenario.integrator.progress = RunProgress(scenario, &status);
  const RunResult run = RunScenario(std::move(scenario), run_options);
  status.Finish();
  if (InterruptRequested()) {
    std::cerr << "sixdof run: interrupted (signal " << InterruptSignal() << "); nothing written\n";
    return ExitInterrupted();
  }
  AddRunFiles(spec, run, &files, columns);
  files.Commit();

  const SimulationResult<double>& result = run.result;
  if (!options.quiet) {
    const FlightSummary flight = SummarizeFlight(CalcOutputRows(run.scenario.model, result));
    std::cout << "sixdof run: " << ToString(result.status) << " (" << ToString(result.reason)
              << ") at t = " << result.final_sample().time_s << " s after "
              << result.stats.steps << " steps; " << FlightLine(flight) << "; wrote " << out.string()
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
