#include "identification/fit_identifiability.h"

#include <cmath>
#include <string>

#include "sixdof/core/format_number.h"

namespace sixdof::internal {
namespace {

void CheckEstimates(const FitOptions& options, FitSummary* summary) {
  for (const ParameterEstimate& p : summary->parameters) {
    if (p.at_bound) {
      summary->identifiability_warnings.push_back(
          p.name + " = " + FormatNumber(p.estimate) + " is at a bound: the data did not place it");
      continue;
    }
    if (!std::isfinite(p.std_error)) continue;
    const std::string value = p.name + " = " + FormatNumber(p.estimate) + " +- " + FormatNumber(p.std_error);
    if (p.max_std_error) {
      if (p.std_error > *p.max_std_error) {
        summary->identifiability_warnings.push_back(
            value + ": the standard error exceeds the parameter's max_std_error = " +
            FormatNumber(*p.max_std_error));
      }
    } else if (options.max_relative_std_error > 0.0 &&
               p.std_error > options.max_relative_std_error * std::abs(p.estimate)) {
      summary->identifiability_warnings.push_back(
          value + ": the standard error exceeds fit.max_relative_std_error = " +
          FormatNumber(options.max_relative_std_error) + " of the estimate");
    }
  }
}

void CheckCorrelations(const FitOptions& options, FitSummary* summary) {
  if (!(options.max_correlation < 1.0)) return;
  const Eigen::MatrixXd& c = summary->correlation;
  for (Eigen::Index a = 0; a < c.rows(); ++a) {
    for (Eigen::Index b = a + 1; b < c.cols(); ++b) {
      if (std::abs(c(a, b)) > options.max_correlation) {
        summary->identifiability_warnings.push_back(
            summary->parameters[static_cast<std::size_t>(a)].name + " and " +
            summary->parameters[static_cast<std::size_t>(b)].name + " are correlated " +
            FormatNumber(c(a, b)) + " (above fit.max_correlation = " +
            FormatNumber(options.max_correlation) + "): the data determine a combination of the two");
      }
    }
  }
}

}  // namespace

void AssessIdentifiability(const FitOptions& options, FitSummary* summary) {
  summary->identifiability_warnings.clear();
  for (const std::string& name : summary->unidentifiable) {
    summary->identifiability_warnings.push_back(
        name + " lies in a near-null direction of the Jacobian: the data cannot separate it");
  }
  if (!summary->covariance_available && summary->unidentifiable.empty()) {
    summary->identifiability_warnings.push_back("not assessed: " + summary->covariance_message);
  }
  CheckEstimates(options, summary);
  if (summary->covariance_available) CheckCorrelations(options, summary);
  summary->identifiability =
      summary->identifiability_warnings.empty() ? "identified" : "poorly_identified";
}

}  // namespace sixdof::internal
