#pragma once
// The fit's parameter blocks and the residual statistics at the estimates (fit.cc): raw
// residuals of a flight, re-estimation of the sigmas that are not given, residuals.csv rows and
// per-column statistics, and the note on how sigma was obtained.

#include <string>
#include <vector>

#include "sixdof/identification/fit.h"
#include "sixdof/identification/observation_model.h"

namespace sixdof::internal {

/// One Ceres parameter block (size 1): a fit parameter, for all flights or for one.
struct Block {
  int parameter = 0;
  int flight = -1;  ///< -1: shared
  ParameterMap map;  ///< value = map.offset + map.scale * x
  double x = 0.0;    ///< the solver's variable
  double value() const { return map.offset + map.scale * x; }
};

/// The parameter space of flight f: the blocks that apply to it (shared ones and its own),
/// in block order.
ParameterSpace FlightSpace(const FitSpec& spec, const std::vector<Block>& blocks, int flight);

/// The values of flight f's parameters at the current estimates (FlightSpace order).
std::vector<double> FlightValues(const std::vector<Block>& blocks, int flight);

/// Re-estimates the sigmas that are not given; returns the largest relative change, or a
/// negative number when a simulation failed.
double UpdateEstimatedSigmas(const std::vector<Evaluator>& evaluators, const std::vector<Block>& blocks,
                             std::vector<FlightObservations>* flights, long m, int n);

/// summary->residuals, statistics and reduced_chi_square at the current estimates.
void FillResiduals(const FitSpec& spec, const std::vector<Evaluator>& evaluators,
                   const std::vector<Block>& blocks, const std::vector<FlightObservations>& flights,
                   FitSummary* summary);

/// How the uncertainties were scaled; *estimated: some sigma was estimated.
std::string SigmaNote(const std::vector<FlightObservations>& flights, const FitSpec& spec,
                      double reduced_chi_square, bool* estimated);

}  // namespace sixdof::internal
