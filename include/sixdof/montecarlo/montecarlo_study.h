#pragma once
// A Monte Carlo study: the base problem, the sample design and the metrics, evaluated through
// the study layer (study/evaluator.h) so that a sample is simulated and a metric computed as
// everywhere else. Sample i: inputs Draw(seed, i) -> problem values -> Evaluator::Run<double>
// -> a SampleRecord (failures are statuses, never exceptions).
//
// RunSamples runs a list of sample indices on a Distributor (threads, MPI ranks): the
// coordinator receives every record (in completion order; `on_record` sees each once, e.g. to
// journal it and show progress) and returns them sorted by index, so the result does not
// depend on how the work was divided.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sixdof/montecarlo/montecarlo_spec.h"
#include "sixdof/montecarlo/sample_design.h"
#include "sixdof/montecarlo/sample_record.h"
#include "sixdof/study/distributor.h"
#include "sixdof/study/evaluator.h"

namespace sixdof {

class MonteCarloStudy {
 public:
  explicit MonteCarloStudy(MonteCarloSpec spec);

  const MonteCarloSpec& spec() const { return spec_; }
  const SampleDesign& design() const { return design_; }
  const Evaluator& evaluator() const { return *evaluator_; }

  /// The metrics of every sample: the file's [[metrics]], then (with [point] enabled)
  /// impact_north_m and impact_east_m of the point unless the file names them.
  const std::vector<MetricSpec>& metrics() const { return evaluator_->request().metrics; }
  /// Indices into metrics() of the point's north and east coordinates (-1: no point).
  int north_metric() const { return north_; }
  int east_metric() const { return east_; }

  /// Sample `index` (thread-safe).
  SampleRecord Compute(std::uint64_t index) const;
  /// Its inputs.
  std::vector<double> Inputs(std::uint64_t index) const { return design_.Draw(spec_.seed, index); }

 private:
  MonteCarloSpec spec_;
  SampleDesign design_;
  std::unique_ptr<Evaluator> evaluator_;
  int north_ = -1;
  int east_ = -1;
};

struct SampleRunOptions {
  std::size_t block = 0;  ///< 0: automatic (about 16 blocks per worker, 1 to 16 samples: a short tail)
  std::function<void(const SampleRecord&)> on_record;  ///< coordinator, each record once
  std::function<bool()> stop;                          ///< e.g. SIGINT: no new blocks
};

/// Runs `indices` (ascending) on `distributor`; on the coordinator, the records sorted by
/// index (those finished, when stopped), elsewhere empty.
std::vector<SampleRecord> RunSamples(const MonteCarloStudy& study,
                                     const std::vector<std::uint64_t>& indices,
                                     Distributor& distributor, const SampleRunOptions& options);

}  // namespace sixdof
