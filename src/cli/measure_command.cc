#include "cli/measure_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>

#include "cli/exit_codes.h"
#include "cli/validators.h"
#include "sixdof/core/error.h"
#include "sixdof/core/format_number.h"
#include "sixdof/identification/synthetic.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/core/output_set.h"

namespace sixdof::cli {

void SetUpMeasureCommand(CLI::App& app, MeasureOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "measure", "Sample a simulated flight at regular times with seeded Gaussian noise and write "
                 "a measurement file for `sixdof fit` (round-trip tests, experiment planning).");
  cmd->add_option("problem", options.problem_file, "Problem file (TOML)")->required();
  cmd->add_option("--columns", options.columns,
                  "Observables, trajectory.csv column names, comma-separated")
      ->required()->delimiter(',');
  cmd->add_option("--sigma", options.sigma,
                  "Noise standard deviation per column (column units), or one for all")
      ->required()->delimiter(',');
  cmd->add_option("--every", options.every_s, "Sample spacing (s) per column, or one for all")
      ->required()->delimiter(',');
  cmd->add_option("--seed", options.seed, "Seed of the noise (std::mt19937_64 + Box-Muller)")->required();
  cmd->add_option("--out", options.out_file, "Measurement file to write (CSV)")->required()->check(NonEmpty());
  cmd->add_option("--start", options.start_s, "First sample time (s; default: the initial time)");
  cmd->add_option("--end", options.end_s, "Last sample time (s; default: the final time)");
  cmd->add_flag("--sigma-columns", options.sigma_columns, "Also write <column>_sigma columns");
  cmd->add_option("--set", options.set_overrides,
                  "Override a problem scalar by its dotted TOML path (repeatable)")
      ->take_last()->allow_extra_args(false);
  cmd->add_flag("--quiet", options.quiet, "Print nothing but errors");
  AddInputPolicyFlags(cmd, options.input);
}

int RunMeasureCommand(const MeasureOptions& options) {
  ApplyInputPolicy(options.input);
  const ProblemSpec spec = LoadProblem(options.problem_file, options.set_overrides);
  ValidateProblem(spec);
  SyntheticOptions o;
  o.columns = options.columns;
  o.sigma = options.sigma;
  o.every_s = options.every_s;
  if (!std::isnan(options.start_s)) o.start_s = options.start_s;
  if (!std::isnan(options.end_s)) o.end_s = options.end_s;
  o.seed = options.seed;
  o.sigma_columns = options.sigma_columns;
  o.max_samples = static_cast<long>(options.input.max_samples);
  MeasurementSet m;
  try {
    m = SampleMeasurements(spec, o);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e) != nullptr) throw;
    std::cerr << "sixdof measure: " << e.what() << "\n";
    return kExitNumericalFailure;
  }
  const auto join = [](const auto& items, auto&& text) {
    std::string s;
    for (const auto& item : items) s += (s.empty() ? "" : ",") + text(item);
    return s;
  };
  const std::string columns = join(o.columns, [](const std::string& c) { return c; });
  const std::string sigmas = join(o.sigma, [](double v) { return FormatNumber(v); });
  const std::string every = join(o.every_s, [](double v) { return FormatNumber(v); });
  const std::vector<std::string> comment = {
      "sixdof measure " + std::string(SIXDOF_VERSION) + ": " + spec.source_file + ", seed " +
          std::to_string(o.seed),
      "columns " + columns + "; sigma " + sigmas + "; every " + every + " s"};
  const std::filesystem::path out(options.out_file);
  const std::filesystem::path dir = out.has_parent_path() ? out.parent_path() : std::filesystem::path(".");
  OutputSet files(dir, OutputSet::Ownership::kFiles);
  files.Add(out.filename(), FormatMeasurementsCsv(m, comment));
  files.Commit();
  if (!options.quiet) {
    std::cout << "sixdof measure: wrote " << m.time_s.size() << " rows, " << m.CountObservations()
              << " values to " << out.string() << "\n";
  }
  return kExitOk;
}

}  // namespace sixdof::cli
