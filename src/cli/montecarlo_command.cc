#include "cli/montecarlo_command.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include "cli/default_threads.h"
#include "cli/exit_codes.h"
#include "cli/plot_montecarlo.h"
#include "cli/progress.h"
#include "sixdof/core/error.h"
#include "sixdof/core/interrupt.h"
#include "sixdof/montecarlo/linear_covariance.h"
#include "sixdof/montecarlo/load_montecarlo.h"
#include "sixdof/montecarlo/montecarlo_schema.h"
#include "sixdof/montecarlo/sample_journal.h"
#include "sixdof/montecarlo/write_montecarlo.h"

namespace sixdof::cli {
namespace {

namespace fs = std::filesystem;

fs::path DefaultOut(const std::string& file, const std::string& name) {
  const fs::path path(file);
  // problems/montecarlo/<name>/montecarlo.toml -> results/<name>/
  if (path.stem() == "montecarlo" && !name.empty()) return fs::path("results") / name;
  return fs::path("results") / path.stem();
}

/// "17,942" -> {17, 942}, each < samples.
std::vector<std::uint64_t> ParseOnly(const std::string& text, long samples) {
  std::vector<std::uint64_t> indices;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    std::uint64_t value = 0;
    bool ok = !item.empty() && item.size() < 19;
    for (const char c : item) ok = ok && c >= '0' && c <= '9';
    if (ok) value = std::stoull(item);
    if (!ok || value >= static_cast<std::uint64_t>(samples)) {
      throw InputError(InputIssue{"", "--only", 0, text,
                                  "comma-separated sample indices from 0 to " +
                                      std::to_string(samples - 1) + " (e.g. --only 17,942)"});
    }
    indices.push_back(value);
    start = comma + 1;
  }
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  return indices;
}

/// The study on the coordinator: the file, --set and the flags. InputError on bad input.
MonteCarloSpec LoadStudy(const MonteCarloOptions& o) {
  MonteCarloSpec spec = LoadMonteCarlo(o.file, o.set_overrides);
  if (o.samples > 0) spec.samples = o.samples;
  if (o.seed >= 0) spec.seed = static_cast<std::uint64_t>(o.seed);
  if (o.linear) spec.linear = true;
  if (o.block > 0) spec.block = o.block;
  return spec;
}

std::string IndexText(const std::vector<std::uint64_t>& indices) {
  std::string text;
  for (const std::uint64_t i : indices) text += std::to_string(i) + ",";
  return text;
}

std::vector<std::uint64_t> IndicesOf(const std::string& text) {
  std::vector<std::uint64_t> indices;
  std::size_t start = 0;
  for (std::size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1) {
    indices.push_back(std::stoull(text.substr(start, comma - start)));
  }
  return indices;
}

void PrintSummary(const MonteCarloSpec& spec, const MonteCarloSummary& s, const fs::path& out,
                  bool plots) {
  std::cout << "sixdof montecarlo " << spec.name << ": " << s.samples << " samples, " << s.failed
            << " failed";
  for (const auto& [status, count] : s.by_status) {
    if (status != "ok") std::cout << " (" << status << " " << count << ")";
  }
  std::cout << "\n";
  for (const MonteCarloSummary::Metric& m : s.metrics) {
    char line[256];
    std::snprintf(line, sizeof line, "  %-28s mean %-12.6g sigma %-12.6g p99 %-12.6g", m.name.c_str(),
                  m.mean, m.std_dev, m.p99);
    std::cout << line;
    if (m.linear_std_dev >= 0.0) std::printf("linear sigma %.6g", m.linear_std_dev);
    std::cout << "\n";
    for (const std::string& e : m.exceedance) std::cout << "    " << e << "\n";
  }
  if (s.cep_m >= 0.0) std::printf("  dispersion point CEP %.6g m\n", s.cep_m);
  std::cout << "  results: " << out.string()
            << "/{samples.csv,statistics.json,ellipses.csv,running_mean.csv"
            << (spec.linear ? ",linear.csv" : "") << ",montecarlo.resolved.toml}\n";
  if (plots) std::cout << "  plots:   " << (out / "plots").string() << "/\n";
}

}  // namespace

void SetUpMonteCarloCommand(CLI::App& app, MonteCarloOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "montecarlo",
      "Dispersion analysis: fly the base problem of a Monte Carlo file with dispersed inputs "
      "(launch, spin, fin cant, asymmetry, mass, aerodynamic scales, wind) and report the "
      "distribution of its metrics, exceedance probabilities and impact ellipses; --linear adds "
      "the first-order covariance from exact derivatives. Runs on threads and under mpirun.");
  cmd->add_option("file", options.file,
                  "Monte Carlo file (TOML), e.g. "
                  "problems/montecarlo/basic_finner_dispersion/montecarlo.toml")
      ->required();
  cmd->add_option("--out", options.out_dir,
                  "Output folder (default: results/<name>/, the study's name)")
      ->check(NonEmpty());
  cmd->add_option("--samples", options.samples, "Number of samples (default: the file's)")
      ->check(CLI::Range(1L, 1'000'000'000L));
  cmd->add_option("--threads", options.threads,
                  "Threads per process (default: every core, shared by the ranks an MPI "
                  "launcher started on the machine)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--block", options.block,
                  "Samples per work block handed to a thread or rank (default: the file's, or "
                  "automatic)")
      ->check(CLI::Range(1L, 1'000'000L));
  cmd->add_option("--seed", options.seed, "Seed (default: the file's)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--resume", options.resume,
                "Continue an interrupted run in the same folder: keep its finished samples");
  cmd->add_option("--only", options.only,
                  "Run only these samples (comma-separated indices): their rows as in the "
                  "full run");
  cmd->add_flag("--linear", options.linear,
                "Also the linear covariance analysis at the nominal point (as [montecarlo] "
                "linear = true)");
  cmd->add_flag("--no-plots", options.no_plots, "Do not run gnuplot");
  AddBaseSetOption(cmd, options.set_overrides);
  cmd->add_flag("--quiet", options.quiet, "Print nothing but errors");
  AddInputPolicyFlags(cmd, options.input);
}

namespace {

/// One run of the command on one process. Every step that the ranks take together
/// (Broadcast, Run) is reached by all of them, also when the coordinator fails: it then
/// broadcasts the exit code first.
class Session {
 public:
  Session(const MonteCarloOptions& options, Distributor& distributor)
      : o_(options), d_(distributor), coordinator_(distributor.is_coordinator()) {}

  /// Rank 0 reads the study, locks the folder and opens the journal; the others parse the
  /// resolved study it sends. kExitOk, or the input error's code (on every rank).
  int Prepare() {
    std::string text, error_text;
    int code = kExitOk;
    if (coordinator_) {
      try {
        spec_ = LoadStudy(o_);
        out_ = o_.out_dir.empty() ? DefaultOut(o_.file, spec_->name) : fs::path(o_.out_dir);
        if (!o_.only.empty() && o_.resume) {
          throw InputError(InputIssue{"", "--only", 0, o_.only, "either --only or --resume"});
        }
        // The wanted samples, checked before anything is written: --only's, else all.
        if (!o_.only.empty()) wanted_ = ParseOnly(o_.only, spec_->samples);
        for (long i = 0; o_.only.empty() && i < spec_->samples; ++i) wanted_.push_back(i);
        files_.emplace(out_);
        files_->Lock();
        study_.emplace(*spec_);
        journal_.emplace(out_, StudyFingerprint(*spec_), study_->metrics().size(), o_.resume);
        text = FormatResolvedMonteCarlo(*spec_);
      } catch (const InputError& e) {
        error_text = std::string("sixdof: input error:\n") + e.what();
        code = kExitInputError;
      } catch (const OutputFolderError& e) {
        error_text = std::string("sixdof: output folder: ") + e.what();
        code = kExitInputError;
      }
    }
    code = d_.BroadcastInt(code);
    if (code != kExitOk) {
      if (coordinator_) std::cerr << error_text << "\n";
      return code;
    }
    text = d_.Broadcast(text);
    if (!coordinator_) {
      spec_ = ParseMonteCarlo(text, "montecarlo.resolved.toml");
      study_.emplace(*spec_);
    }
    return kExitOk;
  }

  /// The samples to run (the wanted ones the journal does not hold), on every rank.
  void Plan() {
    std::vector<std::uint64_t> pending;
    if (coordinator_) {
      for (const std::uint64_t i : wanted_) {
        const auto it = journal_->records().find(i);
        if (it == journal_->records().end()) pending.push_back(i);
        else records_.push_back(it->second);
      }
      if (!o_.quiet && !records_.empty()) {
        std::cerr << "montecarlo: resuming: " << records_.size() << " samples from the journal, "
                  << pending.size() << " to run\n";
      }
    }
    pending_ = IndicesOf(d_.Broadcast(IndexText(pending)));
  }

  /// Runs the samples; false when interrupted (the journal keeps what was done).
  bool Run() {
    ProgressLine progress("montecarlo", pending_.size(), VerbosityOf(o_.quiet || !coordinator_, false));
    SampleRunOptions run;
    run.block = static_cast<std::size_t>(spec_->block);
    run.stop = [] { return InterruptRequested(); };
    run.on_record = [&](const SampleRecord& r) {
      journal_->Append(r);
      progress.Tick(!r.ok());
    };
    const std::vector<SampleRecord> fresh = RunSamples(*study_, pending_, d_, run);
    progress.Finish();
    records_.insert(records_.end(), fresh.begin(), fresh.end());
    std::sort(records_.begin(), records_.end(),
              [](const SampleRecord& a, const SampleRecord& b) { return a.index < b.index; });
    return fresh.size() == pending_.size();
  }

  /// The coordinator's files, plots and summary; the exit code.
  int Finish() {
    std::optional<LinearCovariance> linear;
    if (spec_->linear) linear = RunLinearCovariance(*study_);
    const MonteCarloSummary summary = AddMonteCarloFiles(
        *study_, records_, linear ? &*linear : nullptr, !o_.only.empty(), &*files_);
    files_->Commit();
    journal_->Remove();
    bool plots = false;
    if (!o_.no_plots) plots = WriteMonteCarloPlots(out_, o_.quiet) == kExitOk;
    if (!o_.quiet) PrintSummary(*spec_, summary, out_, plots);
    if (linear && !linear->ok()) {
      std::cerr << "montecarlo: linear analysis: " << ToString(linear->status) << ": "
                << linear->message << "\n";
    }
    return summary.failed > 0 || (linear && !linear->ok()) ? kExitNumericalFailure : kExitOk;
  }

  bool coordinator() const { return coordinator_; }
  std::size_t done() const { return records_.size(); }
  const fs::path& out() const { return out_; }

 private:
  const MonteCarloOptions& o_;
  Distributor& d_;
  bool coordinator_;
  std::optional<MonteCarloSpec> spec_;
  std::optional<MonteCarloStudy> study_;
  std::optional<OutputSet> files_;
  std::optional<SampleJournal> journal_;
  fs::path out_;
  std::vector<std::uint64_t> wanted_;   ///< coordinator: the samples of the result
  std::vector<std::uint64_t> pending_;  ///< every rank: those the journal does not hold
  std::vector<SampleRecord> records_;
};

}  // namespace

int RunMonteCarloCommand(const MonteCarloOptions& options) {
  ApplyInputPolicy(options.input);
  const int threads = options.threads > 0 ? options.threads : DefaultThreads();
  const std::unique_ptr<Distributor> distributor = MakeDistributor(threads);
  Session session(options, *distributor);
  if (const int code = session.Prepare(); code != kExitOk) return code;
  session.Plan();
  const bool complete = session.Run();
  if (!session.coordinator()) return distributor->BroadcastInt(0);
  if (!complete) {
    std::cerr << "montecarlo: interrupted after " << session.done() << " samples; the journal "
              << (session.out() / kOutputJournal).string()
              << " keeps them: run again with --resume\n";
    return distributor->BroadcastInt(ExitInterrupted());
  }
  // Every rank waits for the coordinator's exit code, also when writing the result fails.
  int code = kExitFailure;
  std::exception_ptr failure;
  try {
    code = session.Finish();
  } catch (...) {
    failure = std::current_exception();
  }
  distributor->BroadcastInt(code);
  if (failure) std::rethrow_exception(failure);
  return code;
}

}  // namespace sixdof::cli
