#pragma once
// The identifiability rule of a finished fit (fit.cc): what makes an estimate "poorly
// identified" (FitSummary::identifiability), problems/fit/README.md "Identifiability".

#include "sixdof/identification/fit.h"

namespace sixdof::internal {

/// Sets summary->identifiability and identifiability_warnings from the estimates, their
/// standard errors and correlations. An estimate is poorly identified when
/// - it lies in a near-null direction of the Jacobian (summary->unidentifiable), or no
///   covariance could be computed at all;
/// - its standard error exceeds its parameter's max_std_error, or without one
///   options.max_relative_std_error |estimate| (0 disables);
/// - it is at a bound (its standard error is not meaningful);
/// - its correlation with another estimate exceeds options.max_correlation in magnitude (1
///   disables): the data determine a combination of the two, not each.
void AssessIdentifiability(const FitOptions& options, FitSummary* summary);

}  // namespace sixdof::internal
