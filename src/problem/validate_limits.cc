#include "problem/validate_limits.h"

#include <cmath>
#include <tuple>

#include "sixdof/environment/ardc1959.h"
#include "sixdof/environment/us1976.h"
#include "sixdof/input/input_file.h"
#include "sixdof/input/value_text.h"

namespace sixdof::internal {
namespace {

/// Below this DOPRI5's error estimate is round-off (double: 2.2e-16; a safety factor of 45).
constexpr double kMinRelativeTolerance = 1e-14;

void CheckTolerances(const ProblemSpec& spec, const FailFunction& fail) {
  const IntegratorSpec& g = spec.integrator;
  if ((g.method == "dopri5" || g.method == "dop853") && std::isfinite(g.relative_tolerance) && g.relative_tolerance > 0.0 &&
      g.relative_tolerance < kMinRelativeTolerance) {
    fail("integrator.relative_tolerance", FormatDouble(g.relative_tolerance),
         ">= 1e-14: below it the error estimate of DOPRI5 is the round-off of double and the "
         "steps would shrink to the step guard");
  }
}

void CheckSampleCount(const ProblemSpec& spec, const FailFunction& fail) {
  const OutputSpec& o = spec.output;
  const double span = spec.termination.time_s - spec.initial.time_s;
  if (o.every_steps > 0 || !(o.every_s > 0.0) || !std::isfinite(span) || !(span > 0.0)) return;
  const double count = std::floor(span / o.every_s) + 1.0;
  const std::uintmax_t limit = CurrentInputPolicy().max_samples;
  if (count > static_cast<double>(limit)) {
    fail("output.every_s", FormatDouble(o.every_s),
         "a sample spacing giving at most " + std::to_string(limit) + " samples from t = " +
             FormatDouble(spec.initial.time_s) + " to " + FormatDouble(spec.termination.time_s) +
             " s (this one gives " + FormatDouble(count) + "; --max-samples raises the limit)");
  }
}

void CheckDensityDeviation(const ProblemSpec& spec, const FailFunction& fail) {
  const auto& d = spec.atmosphere.density_deviation;
  if (!d || !std::isfinite(d->scale)) return;
  if (d->constant) {
    const double v = d->scale * *d->constant;
    if (std::isfinite(v) && !(v > -1.0)) {
      fail("atmosphere.density_deviation.constant", FormatDouble(*d->constant),
           "> -1 (times scale): the density is rho_A (1 + D), eq 21, and must stay positive");
    }
    return;
  }
  for (std::size_t i = 0; i < d->values.size(); ++i) {
    const double v = d->scale * d->values[i];
    if (std::isfinite(v) && !(v > -1.0)) {
      fail("atmosphere.density_deviation.values", FormatDouble(d->values[i]),
           "values > -1 (times scale) at every breakpoint (value " + std::to_string(i + 1) +
               " is not): the density is rho_A (1 + D), eq 21, and must stay positive");
      return;
    }
  }
}

void CheckInitialAltitude(const ProblemSpec& spec, const FailFunction& fail) {
  const std::string& model = spec.atmosphere.model;
  double low = -HUGE_VAL, high = HUGE_VAL;
  if (model == "us1976") {
    low = kUs1976MinAltitudeM;
    high = kUs1976MaxAltitudeM;
  } else if (model == "ardc1959") {
    low = kArdc1959MinAltitudeM;
    high = kArdc1959MaxAltitudeM;
  } else if (const auto range = SoundingRangeM(spec)) {
    std::tie(low, high) = *range;  // from the lowest level
  }
  const double h = spec.initial.altitude_m;
  if (std::isfinite(h) && (h < low || h > high)) {
    fail("initial.altitude_m", FormatDouble(h),
         "an altitude within the range of atmosphere.model = \"" + model + "\", " +
             FormatDouble(low) + " to " + FormatDouble(high) +
             " m (the model does not extrapolate; atmosphere.model = \"constant\" flies anywhere)");
  }
}

void CheckTableSizes(const ProblemSpec& spec, const FailFunction& fail) {
  const std::uintmax_t limit = CurrentInputPolicy().max_table_points;
  const auto check = [&](const std::string& path, const TableSpec& t) {
    if (t.values.size() > limit) {
      fail(path, std::to_string(t.values.size()) + " points",
           "a table of at most " + std::to_string(limit) + " grid points (--max-table-points "
           "raises the limit)");
    }
  };
  for (const auto& [name, table] : spec.aero.tables) check("aero." + name, table);
  if (spec.atmosphere.density_deviation) check("atmosphere.density_deviation", *spec.atmosphere.density_deviation);
  if (const auto& s = spec.atmosphere.sounding; s && s->geopotential_height_m.size() > limit) {
    fail("atmosphere.sounding.geopotential_height_m",
         std::to_string(s->geopotential_height_m.size()) + " levels",
         "a sounding of at most " + std::to_string(limit) + " levels (--max-table-points raises "
         "the limit)");
  }
}

}  // namespace

void CheckLimits(const ProblemSpec& spec, const FailFunction& fail) {
  CheckTolerances(spec, fail);
  CheckSampleCount(spec, fail);
  CheckDensityDeviation(spec, fail);
  CheckInitialAltitude(spec, fail);
  CheckTableSizes(spec, fail);
  CheckPowered(spec, fail);
  CheckWeather(spec, fail);
}

}  // namespace sixdof::internal
