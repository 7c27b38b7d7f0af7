#include "identification/fit_residuals.h"

#include <cmath>
#include <limits>

#include "sixdof/core/format_number.h"

namespace sixdof::internal {
namespace {

/// Model-minus-measured of every observation of a flight at the current estimates (angles
/// wrapped); false when the simulation fails.
bool RawResiduals(const Evaluator& evaluator, const std::vector<Block>& blocks, int f,
                  const FlightObservations& obs, std::vector<double>* fitted,
                  std::vector<double>* residuals, std::string* error) {
  const PointRun<double> run = evaluator.Run<double>(FlightValues(blocks, f));
  if (!run.ok()) {
    *error = ObservationFailure(run.status, run.message);
    return false;
  }
  const std::vector<OutputRow<double>>& rows = run.rows;
  fitted->clear();
  residuals->clear();
  for (const Observation& o : obs.entries) {
    const double model = rows[static_cast<std::size_t>(o.time_index)][o.output_column];
    double d = model - o.measured;
    if (obs.groups[static_cast<std::size_t>(o.group)].angle) d -= 360.0 * std::round(d / 360.0);
    fitted->push_back(model);
    residuals->push_back(d);
  }
  return true;
}

}  // namespace

ParameterSpace FlightSpace(const FitSpec& spec, const std::vector<Block>& blocks, int flight) {
  std::vector<StudyParameter> parameters;
  for (const Block& b : blocks) {
    if (b.flight >= 0 && b.flight != flight) continue;
    const FitParameter& p = spec.parameters[static_cast<std::size_t>(b.parameter)];
    parameters.push_back({p.path, p.paths});
  }
  return ParameterSpace(std::move(parameters));
}

std::vector<double> FlightValues(const std::vector<Block>& blocks, int flight) {
  std::vector<double> values;
  for (const Block& b : blocks) {
    if (b.flight < 0 || b.flight == flight) values.push_back(b.value());
  }
  return values;
}

double UpdateEstimatedSigmas(const std::vector<Evaluator>& evaluators, const std::vector<Block>& blocks,
                             std::vector<FlightObservations>* flights, long m, int n) {
  double change = 0.0;
  const double dof_fraction = 1.0 - static_cast<double>(n) / static_cast<double>(m);
  for (std::size_t f = 0; f < flights->size(); ++f) {
    FlightObservations& obs = (*flights)[f];
    std::vector<double> fitted, residuals;
    std::string error;
    if (!RawResiduals(evaluators[f], blocks, static_cast<int>(f), obs, &fitted, &residuals, &error)) return -1.0;
    for (std::size_t g = 0; g < obs.groups.size(); ++g) {
      ObservationGroup& group = obs.groups[g];
      if (!group.any_estimated) continue;
      double sum = 0.0;
      long count = 0;
      for (std::size_t k = 0; k < obs.entries.size(); ++k) {
        if (obs.entries[k].group != static_cast<int>(g) || obs.entries[k].sigma_given) continue;
        sum += residuals[k] * residuals[k];
        ++count;
      }
      double sigma = std::sqrt(sum / (static_cast<double>(count) * dof_fraction));
      if (!(sigma > 0.0)) sigma = std::numeric_limits<double>::min();  // an exact fit
      change = std::max(change, std::abs(sigma / group.estimated_sigma - 1.0));
      group.estimated_sigma = sigma;
      for (Observation& o : obs.entries) {
        if (o.group == static_cast<int>(g) && !o.sigma_given) o.sigma = sigma;
      }
    }
  }
  return change;
}

void FillResiduals(const FitSpec& spec, const std::vector<Evaluator>& evaluators,
                   const std::vector<Block>& blocks, const std::vector<FlightObservations>& flights,
                   FitSummary* summary) {
  double chi2 = 0.0;
  for (std::size_t f = 0; f < flights.size(); ++f) {
    const FlightObservations& obs = flights[f];
    std::vector<double> fitted, residuals;
    std::string error;
    if (!RawResiduals(evaluators[f], blocks, static_cast<int>(f), obs, &fitted, &residuals, &error)) {
      summary->message += "; the simulation at the estimates failed for flight " +
                          spec.flights[f].name + ": " + error;
      continue;
    }
    std::vector<ObservableStatistics> stats(obs.groups.size());
    std::vector<double> sigma_sum2(obs.groups.size(), 0.0);
    std::vector<double> sigma_min(obs.groups.size(), HUGE_VAL), sigma_max(obs.groups.size(), 0.0);
    for (std::size_t g = 0; g < obs.groups.size(); ++g) {
      stats[g].flight = spec.flights[f].name;
      stats[g].column = obs.groups[g].column;
      stats[g].sigma_estimated = obs.groups[g].any_estimated;
    }
    for (std::size_t k = 0; k < obs.entries.size(); ++k) {
      const Observation& o = obs.entries[k];
      ObservableStatistics& s = stats[static_cast<std::size_t>(o.group)];
      const double r = residuals[k];
      const double z = r / o.sigma;
      ++s.count;
      s.rms += r * r;
      s.rms_normalized += z * z;
      s.max_abs = std::max(s.max_abs, std::abs(r));
      s.max_abs_normalized = std::max(s.max_abs_normalized, std::abs(z));
      const std::size_t g = static_cast<std::size_t>(o.group);
      sigma_sum2[g] += o.sigma * o.sigma;
      sigma_min[g] = std::min(sigma_min[g], o.sigma);
      sigma_max[g] = std::max(sigma_max[g], o.sigma);
      chi2 += z * z;
      summary->residuals.push_back({static_cast<int>(f), obs.groups[static_cast<std::size_t>(o.group)].column,
                                    obs.times_s[static_cast<std::size_t>(o.time_index)], o.measured,
                                    fitted[k], r, o.sigma, !o.sigma_given});
    }
    for (std::size_t g = 0; g < stats.size(); ++g) {
      ObservableStatistics& s = stats[g];
      if (s.count == 0) continue;
      const double count = static_cast<double>(s.count);
      s.rms = std::sqrt(s.rms / count);
      s.rms_normalized = std::sqrt(s.rms_normalized / count);
      s.sigma = sigma_min[g] == sigma_max[g] ? sigma_min[g] : std::sqrt(sigma_sum2[g] / count);
      summary->statistics.push_back(s);
    }
  }
  const long dof = summary->observations - summary->parameter_count;
  summary->reduced_chi_square = dof > 0 ? chi2 / static_cast<double>(dof) : std::numeric_limits<double>::quiet_NaN();
}

std::string SigmaNote(const std::vector<FlightObservations>& flights, const FitSpec& spec,
                      double reduced_chi_square, bool* estimated) {
  std::string groups;
  for (std::size_t f = 0; f < flights.size(); ++f) {
    for (const ObservationGroup& g : flights[f].groups) {
      if (!g.any_estimated) continue;
      groups += (groups.empty() ? "" : ", ") + spec.flights[f].name + "/" + g.column + " = " +
                FormatNumber(g.estimated_sigma);
    }
  }
  *estimated = !groups.empty();
  if (*estimated) {
    return "sigma not given for some observations; estimated from their residuals (" + groups +
           "), so the covariance of the estimates is scaled by the residual variance of those "
           "observations";
  }
  return "sigma given for every observation; the covariance is (J^T J)^-1 of the normalized "
         "residuals, not scaled by the residuals (reduced chi-square " +
         FormatNumber(reduced_chi_square) + ")";
}

}  // namespace sixdof::internal
