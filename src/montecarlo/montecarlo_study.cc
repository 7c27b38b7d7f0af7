#include "sixdof/montecarlo/montecarlo_study.h"

#include <algorithm>
#include <stdexcept>

#include "sixdof/study/parameter_space.h"

namespace sixdof {
namespace {

/// The request: the file's metrics and the dispersion point's coordinates.
EvaluationRequest RequestOf(const MonteCarloSpec& spec, int* north, int* east) {
  EvaluationRequest request;
  for (const MonteCarloMetricSpec& m : spec.metrics) request.metrics.push_back(m.metric);
  const auto find_or_add = [&](const char* name) {
    for (std::size_t k = 0; k < request.metrics.size(); ++k) {
      if (request.metrics[k].name == name) return static_cast<int>(k);
    }
    std::string expected;
    MetricSpec metric = *ParseMetricName(name, &expected);
    metric.end_time_s = spec.point.end_time_s;
    metric.min_altitude_m = spec.point.min_altitude_m;
    request.metrics.push_back(metric);
    return static_cast<int>(request.metrics.size() - 1);
  };
  if (spec.point.enabled) {
    *north = find_or_add("impact_north_m");
    *east = find_or_add("impact_east_m");
  }
  return request;
}

ParameterSpace SpaceOf(const SampleDesign& design) {
  std::vector<StudyParameter> parameters;
  for (const std::string& path : design.problem_paths()) {
    StudyParameter p;
    p.name = path;
    p.paths = {path};
    parameters.push_back(std::move(p));
  }
  return ParameterSpace(std::move(parameters));
}

}  // namespace

MonteCarloStudy::MonteCarloStudy(MonteCarloSpec spec)
    : spec_(std::move(spec)), design_(spec_) {
  EvaluationRequest request = RequestOf(spec_, &north_, &east_);
  evaluator_ = std::make_unique<Evaluator>(spec_.base, SpaceOf(design_), std::move(request));
}

SampleRecord MonteCarloStudy::Compute(std::uint64_t index) const {
  SampleRecord record;
  record.index = index;
  try {
    const std::vector<double> values = design_.ProblemValues(Inputs(index));
    const PointRun<double> run = evaluator_->Run<double>(values);
    record.status = run.status;
    record.message = run.message;
    record.steps = run.steps;
    record.metrics = run.metrics;
  } catch (const std::exception& e) {
    record.status = PointStatus::kError;
    record.message = e.what();
  }
  record.metrics.resize(metrics().size(), std::numeric_limits<double>::quiet_NaN());
  return record;
}

std::vector<SampleRecord> RunSamples(const MonteCarloStudy& study,
                                     const std::vector<std::uint64_t>& indices,
                                     Distributor& distributor, const SampleRunOptions& options) {
  const std::size_t workers =
      static_cast<std::size_t>(distributor.ranks()) * distributor.threads_per_rank();
  std::size_t block = options.block;
  if (block == 0) block = std::clamp<std::size_t>(indices.size() / (16 * workers), 1, 16);
  std::vector<std::size_t> positions(indices.size());
  for (std::size_t k = 0; k < positions.size(); ++k) positions[k] = k;
  std::vector<SampleRecord> records;
  records.reserve(distributor.is_coordinator() ? indices.size() : 0);
  distributor.Run(
      positions, block,
      [&](std::size_t k) { return EncodeRecord(study.Compute(indices[k])); },
      [&](std::size_t k, std::string bytes) {
        std::optional<SampleRecord> record = DecodeRecord(bytes);
        if (!record || record->index != indices[k]) {
          throw std::runtime_error("montecarlo: a worker's result could not be decoded");
        }
        if (options.on_record) options.on_record(*record);
        records.push_back(std::move(*record));
      },
      options.stop ? StopRequested(options.stop) : StopRequested());
  std::sort(records.begin(), records.end(),
            [](const SampleRecord& a, const SampleRecord& b) { return a.index < b.index; });
  return records;
}

}  // namespace sixdof
