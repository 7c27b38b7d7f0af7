#pragma once
// Linear covariance analysis: the first-order covariance of every metric,
//     Sigma_y = J Sigma_x J^T,   J = d(metrics)/d(inputs) at the inputs' means,
// with Sigma_x the inputs' covariance (SampleDesign::Covariance, closed forms of each
// distribution). J = J_p T: J_p the derivatives with respect to the problem paths, from one
// forward-mode AD evaluation (Simulate<Jet>, in passes of kJetSize paths), T the inputs' map
// to the paths (identity but for polar pairs). A path the Jet simulation cannot carry (the
// wind and density-deviation tables are double-only) is differentiated by central differences
// of the double simulation with h = 1e-3 of the path's standard deviation (error O(h^2):
// 1e-6 relative of the metric's curvature term at one sigma), and reported as such.
//
// It is exact for a metric linear in the inputs; otherwise the first term of the expansion
// about the mean, which the Monte Carlo beside it checks.

#include <string>
#include <vector>

#include "sixdof/montecarlo/montecarlo_study.h"

namespace sixdof {

struct LinearCovariance {
  PointStatus status = PointStatus::kError;
  std::string message;
  std::vector<double> inputs;                       ///< the expansion point: the inputs' means
  std::vector<double> metrics;                      ///< at that point
  std::vector<std::vector<double>> jacobian;        ///< [metric][input]
  std::vector<std::string> path_method;             ///< per problem path: "ad" or "central_difference"
  std::vector<std::vector<double>> covariance;      ///< [metric][metric]
  long jet_simulations = 0;
  long double_simulations = 0;
  double wall_time_s = 0.0;
  double one_simulation_wall_time_s = 0.0;          ///< a double simulation at the same point
  bool ok() const { return status == PointStatus::kOk; }
};

LinearCovariance RunLinearCovariance(const MonteCarloStudy& study);

}  // namespace sixdof
