#pragma once
// Private to the fit file's schema and loader (fit_schema.cc, load_fit.cc): the fit file as
// written, before the flights' files are read.

#include <map>
#include <string>
#include <vector>

#include "sixdof/identification/fit_spec.h"
#include "sixdof/input/document.h"

namespace sixdof::internal {

using SigmaTable = std::map<std::string, double, std::less<>>;

/// One [[flight]] as written: the flight, its --set entries and its inline problem.
struct FlightInput {
  FitFlight flight;
  std::vector<std::string> set;
  const InputNode* base = nullptr;  ///< [flight.base.*], while reading
};

/// The fit file as written: FitSpec, with [sigma] and the flights as written.
struct FitFileInput {
  FitSpec spec;
  SigmaTable sigma;
  std::vector<FlightInput> flights;
};

}  // namespace sixdof::internal
