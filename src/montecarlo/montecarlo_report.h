#pragma once
// statistics.json and the dispersion point's files (ellipses.csv, point.csv) of a Monte Carlo
// result: the Monte Carlo and, with the linear analysis, the linear covariance side by side.

#include <optional>
#include <string>

#include "montecarlo/metric_statistics.h"
#include "sixdof/montecarlo/dispersion_ellipse.h"
#include "sixdof/montecarlo/linear_covariance.h"

namespace sixdof {

/// The point in the north/east plane: the Monte Carlo's sample dispersion, and the linear
/// analysis' mean (the nominal point) and covariance J Sigma J^T with its ellipses and CEP.
struct PointReport {
  PointDispersion montecarlo;
  std::optional<PointDispersion> linear;  ///< n = 0; mean, covariance, ellipses, cep_normal_m
  double cep_m = 0.0;
};

/// std::nullopt without a point ([point] enabled = false).
std::optional<PointReport> MakePointReport(const MonteCarloStudy& study, const StudyStatistics& s,
                                           const LinearCovariance* linear);

std::string FormatStatisticsJson(const MonteCarloStudy& study, const StudyStatistics& s,
                                 const std::optional<PointReport>& point,
                                 const LinearCovariance* linear, bool only);
std::string FormatEllipsesCsv(const PointReport& point);
std::string FormatPointCsv(const PointReport& point);

}  // namespace sixdof
