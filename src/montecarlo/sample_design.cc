#include "sixdof/montecarlo/sample_design.h"

#include <cmath>
#include <stdexcept>

#include "sixdof/montecarlo/philox.h"

namespace sixdof {
namespace {

constexpr double kDegToRad = 0.017453292519943295;

ScalarDistribution DistributionOf(const DispersedInputSpec& d) {
  switch (d.distribution) {
    case DistributionKind::kNormal:
      return NormalDistribution(d.nominal + d.mean_offset, *d.sigma);
    case DistributionKind::kTruncatedNormal:
      return TruncatedNormalDistribution(d.nominal + d.mean_offset, *d.sigma, *d.lower, *d.upper);
    case DistributionKind::kUniform:
      return UniformDistribution(*d.lower, *d.upper);
    case DistributionKind::kChoice: {
      const std::vector<double> weights =
          d.weights.empty() ? std::vector<double>(d.values.size(), 1.0) : d.weights;
      return DiscreteDistribution(d.values, weights);
    }
  }
  throw std::logic_error("unknown distribution");
}

JointNormalGroup GroupOf(const CorrelatedGroupSpec& g) {
  std::vector<double> mean = g.nominal;
  for (std::size_t k = 0; k < mean.size() && k < g.mean_offsets.size(); ++k) mean[k] += g.mean_offsets[k];
  std::vector<double> covariance;
  for (const auto& row : g.Covariance()) covariance.insert(covariance.end(), row.begin(), row.end());
  CholeskyFailure failure;
  auto group = JointNormalGroup::FromCovariance(std::move(mean), std::move(covariance), &failure);
  if (!group) throw std::logic_error("SampleDesign: " + failure.Message());  // the loader checks
  return std::move(*group);
}

}  // namespace

SampleDesign::SampleDesign(const MonteCarloSpec& spec) {
  polar_.resize(spec.polar.size());
  for (std::size_t p = 0; p < spec.polar.size(); ++p) {
    polar_[p].magnitude = spec.polar[p].nominal_magnitude;
    polar_[p].orientation_deg = spec.polar[p].nominal_orientation_deg;
  }
  const auto add_path = [&](const std::string& path, Target target) {
    problem_paths_.push_back(path);
    targets_.push_back(target);
  };
  for (const DispersedInputSpec& d : spec.dispersed) {
    const int input = static_cast<int>(input_names_.size());
    input_names_.push_back(d.path);
    scalar_.push_back(DistributionOf(d));
    bool polar = false;
    for (std::size_t p = 0; p < spec.polar.size(); ++p) {
      if (d.path == spec.polar[p].name + ".magnitude") polar_[p].magnitude_input = input;
      else if (d.path == spec.polar[p].name + ".orientation_deg") polar_[p].orientation_input = input;
      else continue;
      polar = true;
    }
    if (!polar) add_path(d.path, {input, -1, false});
  }
  for (const CorrelatedGroupSpec& g : spec.correlated) {
    groups_.push_back(GroupOf(g));
    for (const std::string& path : g.paths) {
      add_path(path, {static_cast<int>(input_names_.size()), -1, false});
      input_names_.push_back(path);
    }
  }
  for (std::size_t p = 0; p < spec.polar.size(); ++p) {
    if (polar_[p].magnitude_input < 0 && polar_[p].orientation_input < 0) continue;
    add_path(spec.polar[p].x_path, {-1, static_cast<int>(p), false});
    add_path(spec.polar[p].y_path, {-1, static_cast<int>(p), true});
  }
}

std::vector<double> SampleDesign::Draw(std::uint64_t seed, std::uint64_t index) const {
  std::vector<double> x;
  x.reserve(input_names_.size());
  for (std::size_t k = 0; k < scalar_.size(); ++k) {
    const SampleStream stream(seed, index, static_cast<std::uint32_t>(k));
    x.push_back(sixdof::Draw(scalar_[k], stream.UniformAt(0)));
  }
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const SampleStream stream(seed, index, kGroupStreamBase + static_cast<std::uint32_t>(g));
    std::vector<double> u(groups_[g].size());
    for (std::size_t k = 0; k < u.size(); ++k) u[k] = stream.UniformAt(k);
    const std::vector<double> values = groups_[g].Draw(u);
    x.insert(x.end(), values.begin(), values.end());
  }
  return x;
}

std::vector<double> SampleDesign::Means() const {
  std::vector<double> mean;
  for (const ScalarDistribution& d : scalar_) mean.push_back(Moments(d).mean);
  for (const JointNormalGroup& g : groups_) mean.insert(mean.end(), g.mean().begin(), g.mean().end());
  return mean;
}

std::vector<std::vector<double>> SampleDesign::Covariance() const {
  const std::size_t n = input_names_.size();
  std::vector<std::vector<double>> c(n, std::vector<double>(n, 0.0));
  std::size_t at = 0;
  for (const ScalarDistribution& d : scalar_) {
    c[at][at] = Moments(d).variance;
    ++at;
  }
  for (const JointNormalGroup& g : groups_) {
    const std::size_t m = g.size();
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t j = 0; j < m; ++j) c[at + i][at + j] = g.covariance()[i * m + j];
    }
    at += m;
  }
  return c;
}

std::vector<double> SampleDesign::ProblemValues(std::span<const double> x) const {
  std::vector<double> values;
  values.reserve(targets_.size());
  for (const Target& t : targets_) {
    if (t.input >= 0) {
      values.push_back(x[t.input]);
      continue;
    }
    const Polar& p = polar_[t.polar];
    const double r = p.magnitude_input >= 0 ? x[p.magnitude_input] : p.magnitude;
    const double phi =
        (p.orientation_input >= 0 ? x[p.orientation_input] : p.orientation_deg) * kDegToRad;
    values.push_back(t.y ? r * std::sin(phi) : r * std::cos(phi));
  }
  return values;
}

std::vector<std::vector<double>> SampleDesign::ProblemJacobian(std::span<const double> x) const {
  std::vector<std::vector<double>> jacobian(targets_.size(),
                                            std::vector<double>(input_names_.size(), 0.0));
  for (std::size_t row = 0; row < targets_.size(); ++row) {
    const Target& t = targets_[row];
    if (t.input >= 0) {
      jacobian[row][t.input] = 1.0;
      continue;
    }
    const Polar& p = polar_[t.polar];
    const double r = p.magnitude_input >= 0 ? x[p.magnitude_input] : p.magnitude;
    const double phi =
        (p.orientation_input >= 0 ? x[p.orientation_input] : p.orientation_deg) * kDegToRad;
    // x = r cos(phi), y = r sin(phi); phi in degrees.
    if (p.magnitude_input >= 0) jacobian[row][p.magnitude_input] = t.y ? std::sin(phi) : std::cos(phi);
    if (p.orientation_input >= 0) {
      jacobian[row][p.orientation_input] = (t.y ? r * std::cos(phi) : -r * std::sin(phi)) * kDegToRad;
    }
  }
  return jacobian;
}

}  // namespace sixdof
