#include "sixdof/optimization/dispersed_samples.h"

#include <optional>
#include <stdexcept>

#include "sixdof/problem/problem_schema.h"
#include "study/byte_stream.h"

namespace sixdof {
namespace {

ParameterSpace DesignSpace(const std::vector<DesignVariableSpec>& variables) {
  std::vector<StudyParameter> parameters;
  for (const DesignVariableSpec& v : variables) parameters.push_back({v.path, {v.path}, v.lower, v.upper, v.scale});
  return ParameterSpace(std::move(parameters));
}

using detail::PutBytes;
using detail::PutDouble;
using detail::PutU64;
using detail::ByteReader;

}  // namespace

DispersedSamples::DispersedSamples(const ProblemSpec& base, const MonteCarloSpec& inputs, std::uint64_t seed,
                                   long count, const std::vector<DesignVariableSpec>& variables,
                                   std::vector<MetricSpec> metrics)
    : base_(base), design_(inputs), seed_(seed), count_(count), design_space_(DesignSpace(variables)) {
  request_.metrics = std::move(metrics);
  for (const std::string& path : design_.problem_paths()) {
    int index = -1;
    for (std::size_t i = 0; i < variables.size(); ++i) {
      if (variables[i].path == path) index = static_cast<int>(i);
    }
    design_index_.push_back(index);
    nominal_.push_back(GetScalar(base_, path).value_or(0.0));
  }
}

Evaluator DispersedSamples::SampleEvaluator(std::size_t s, std::vector<double>* offset) const {
  const std::vector<double> values = design_.ProblemValues(design_.Draw(seed_, s));
  std::vector<StudyParameter> written;
  std::vector<double> written_values;
  offset->assign(design_space_.size(), 0.0);
  for (std::size_t j = 0; j < values.size(); ++j) {
    const std::string& path = design_.problem_paths()[j];
    if (design_index_[j] >= 0) {
      (*offset)[static_cast<std::size_t>(design_index_[j])] += values[j] - nominal_[j];
    } else {
      written.push_back({path, {path}});
      written_values.push_back(values[j]);
    }
  }
  ProblemSpec problem = ParameterSpace(std::move(written)).Apply(base_, written_values);
  return Evaluator(std::move(problem), design_space_, request_);
}

ProblemSpec DispersedSamples::SampleProblem(std::size_t s, std::span<const double> x) const {
  std::vector<double> offset;
  const Evaluator evaluator = SampleEvaluator(s, &offset);
  for (std::size_t i = 0; i < offset.size(); ++i) offset[i] += x[i];
  return evaluator.SpecAt(offset);
}

PointResult DispersedSamples::Evaluate(std::size_t s, std::span<const double> x, bool with_gradient) const {
  std::vector<double> offset;
  std::optional<Evaluator> evaluator;
  try {
    evaluator.emplace(SampleEvaluator(s, &offset));
  } catch (const std::exception& e) {  // a drawn value an integer key cannot take
    PointResult failed;
    failed.status = PointStatus::kInvalidPoint;
    failed.message = "sample " + std::to_string(s) + ": " + e.what();
    return failed;
  }
  for (std::size_t i = 0; i < offset.size(); ++i) offset[i] += x[i];
  PointResult result = evaluator->Evaluate(offset, with_gradient);
  if (!result.ok()) result.message = "sample " + std::to_string(s) + ": " + result.message;
  return result;
}

std::vector<PointResult> DispersedSamples::EvaluateAll(std::span<const double> x, bool with_gradient,
                                                       Distributor& distributor) const {
  const std::vector<double> point(x.begin(), x.end());
  std::vector<std::size_t> indices(size());
  for (std::size_t s = 0; s < indices.size(); ++s) indices[s] = s;
  std::vector<std::string> bytes(size());  // the coordinator's, as the distributor delivers them
  distributor.Run(
      indices, 1, [&](std::size_t s) { return SerializePointResult(Evaluate(s, point, with_gradient)); },
      [&](std::size_t s, std::string result) { bytes[s] = std::move(result); }, {});
  if (distributor.ranks() > 1) {  // the same bytes on every rank
    std::string all;
    for (const std::string& b : bytes) PutBytes(all, b);
    all = distributor.Broadcast(std::move(all));
    ByteReader reader(all, "dispersed samples");
    for (std::string& b : bytes) b = reader.Bytes();
  }
  std::vector<PointResult> results;
  for (const std::string& b : bytes) results.push_back(DeserializePointResult(b));
  return results;
}

std::string SerializePointResult(const PointResult& r) {
  std::string out;
  PutU64(out, static_cast<std::uint64_t>(r.status));
  PutBytes(out, r.message);
  PutU64(out, r.metrics.size());
  for (double m : r.metrics) PutDouble(out, m);
  PutU64(out, r.has_gradient ? r.gradient.size() : 0);
  for (const std::vector<double>& row : r.has_gradient ? r.gradient : std::vector<std::vector<double>>{}) {
    PutU64(out, row.size());
    for (double g : row) PutDouble(out, g);
  }
  PutU64(out, r.has_gradient ? 1 : 0);
  return out;
}

PointResult DeserializePointResult(const std::string& bytes) {
  ByteReader in(bytes, "dispersed samples");
  PointResult r;
  r.status = static_cast<PointStatus>(in.U64());
  r.message = in.Bytes();
  r.metrics.resize(in.U64());
  for (double& m : r.metrics) m = in.Double();
  r.gradient.resize(in.U64());
  for (std::vector<double>& row : r.gradient) {
    row.resize(in.U64());
    for (double& g : row) g = in.Double();
  }
  r.has_gradient = in.U64() != 0;
  return r;
}

}  // namespace sixdof
