// The registry of montecarlo.toml (data tables of problems/montecarlo/FORMAT.md); the checks
// that need the base problem are load_montecarlo.cc's.

#include "sixdof/montecarlo/montecarlo_schema.h"

#include <array>
#include <cmath>

#include "sixdof/core/format_number.h"
#include "sixdof/input/schema_builders.h"
#include "sixdof/input/schema_writer.h"
#include "sixdof/problem/problem_schema.h"
#include "study/metric_schema.h"

namespace sixdof {

const char* ToString(DistributionKind kind) {
  switch (kind) {
    case DistributionKind::kNormal: return "normal";
    case DistributionKind::kTruncatedNormal: return "truncated_normal";
    case DistributionKind::kUniform: return "uniform";
    case DistributionKind::kChoice: return "choice";
  }
  return "?";
}

std::vector<std::vector<double>> CorrelatedGroupSpec::Covariance() const {
  if (!covariance.empty()) return covariance;
  std::vector<std::vector<double>> c = correlation;
  for (std::size_t i = 0; i < c.size() && i < sigmas.size(); ++i) {
    for (std::size_t j = 0; j < c[i].size() && j < sigmas.size(); ++j) c[i][j] *= sigmas[i] * sigmas[j];
  }
  return c;
}

namespace {

using namespace std::string_view_literals;
using D = DispersedInputSpec;

constexpr std::array kDistributions = {
    std::pair{"normal"sv, DistributionKind::kNormal},
    std::pair{"truncated_normal"sv, DistributionKind::kTruncatedNormal},
    std::pair{"uniform"sv, DistributionKind::kUniform},
    std::pair{"choice"sv, DistributionKind::kChoice}};

bool IsNormalKind(const D& d) {
  return d.distribution == DistributionKind::kNormal ||
         d.distribution == DistributionKind::kTruncatedNormal;
}
bool HasBounds(const D& d) {
  return d.distribution == DistributionKind::kTruncatedNormal ||
         d.distribution == DistributionKind::kUniform;
}
bool IsChoice(const D& d) { return d.distribution == DistributionKind::kChoice; }

/// The parameters a distribution needs and takes, after its table is read.
void FinishDispersed(void* item, ReadScope& scope) {
  D& d = As<D>(item);
  d.line = scope.line();
  const char* name = ToString(d.distribution);
  // A resolved copy writes every key: what is not taken is refused only when not empty.
  const auto not_taken = [&](std::string_view key, bool taken, bool empty) {
    if (!taken && !empty) {
      scope.Issue(key, std::string("no ") + std::string(key) + " for a " + name +
                           " distribution (remove it)");
    }
  };
  not_taken("sigma", IsNormalKind(d), !d.sigma);
  not_taken("mean_offset", IsNormalKind(d), d.mean_offset == 0.0);
  not_taken("lower", HasBounds(d), !d.lower);
  not_taken("upper", HasBounds(d), !d.upper);
  not_taken("values", IsChoice(d), d.values.empty());
  not_taken("weights", IsChoice(d), d.weights.empty());
  if (HasBounds(d) && d.lower && d.upper && !(*d.lower < *d.upper)) {
    scope.Issue("upper", "a number > lower = " + FormatDouble(*d.lower));
  }
  if (IsChoice(d) && !d.weights.empty()) {
    double total = 0.0;
    for (double w : d.weights) total += w;
    if (d.weights.size() != d.values.size()) {
      scope.Issue("weights", "one weight per value (" + std::to_string(d.values.size()) + ")");
    } else if (!(total > 0.0)) {
      scope.Issue("weights", "weights >= 0 that are not all zero");
    }
  }
}

const Schema& DispersedSchema() {
  static const Schema schema = SchemaOf<D>(
      "[[dispersed]] table",
      {Key<&D::path>("path", "",
                     "a numeric scalar of the base problem (any --set path: initial.p_radps, "
                     "aero.fin_cant_deg, aero.cx.scale, wind.east_mps_table[2]) or "
                     "<polar>.magnitude, <polar>.orientation_deg")
           .Require(kRequired),
       EnumKey<&kDistributions, &D::distribution>("distribution", "the input's distribution"),
       Key<&D::mean_offset>("mean_offset", "", "normal: mean minus the base problem's value")
           .Check({Finite()}),
       Key<&D::sigma>("sigma", "", "normal: standard deviation (of the untruncated normal)")
           .Check({Finite(), Greater(0.0)})
           .Require({&RequirementOf<D, &IsNormalKind>, "for a normal distribution"}),
       Key<&D::lower>("lower", "", "truncated_normal, uniform: lowest value (of the path)")
           .Check({Finite()})
           .Require({&RequirementOf<D, &HasBounds>, "for a uniform distribution"}),
       Key<&D::upper>("upper", "", "truncated_normal, uniform: highest value")
           .Check({Finite()})
           .Require({&RequirementOf<D, &HasBounds>, "for a uniform distribution"}),
       Key<&D::values>("values", "", "choice: the values")
           .Check({Finite()})
           .Require({&RequirementOf<D, &IsChoice>, "for a choice distribution"}),
       Key<&D::weights>("weights", "", "choice: relative weights, >= 0")
           .Check({Finite(), AtLeast(0.0)})
           .DefaultDoc("equal")},
      {}, &FinishDispersed);
  return schema;
}

void FinishGroup(void* item, ReadScope& scope);

const Schema& CorrelatedSchema() {
  using G = CorrelatedGroupSpec;
  static const Schema schema = SchemaOf<G>(
      "[[correlated]] table",
      {Key<&G::paths>("paths", "", "the jointly normal inputs (problem scalar paths)")
           .Require(kRequired),
       Key<&G::mean_offsets>("mean_offsets", "", "means minus the base problem's values")
           .Check({Finite()})
           .DefaultDoc("zeros"),
       Key<&G::sigmas>("sigmas", "", "standard deviations (with correlation)")
           .Check({Finite(), Greater(0.0)}),
       Key<&G::correlation>("correlation", "", "correlation matrix (with sigmas)")
           .Check({Finite()}),
       Key<&G::covariance>("covariance", "", "covariance matrix (instead of sigmas, correlation)")
           .Check({Finite()})},
      {}, &FinishGroup);
  return schema;
}

/// Shapes of a group: square symmetric matrices of the paths' size, a unit diagonal.
void FinishGroup(void* item, ReadScope& scope) {
  CorrelatedGroupSpec& g = As<CorrelatedGroupSpec>(item);
  g.line = scope.line();
  const std::size_t n = g.paths.size();
  const std::string size = std::to_string(n);
  if (n < 2) scope.Issue("paths", "two or more paths (a single input is a [[dispersed]] normal)");
  if (!g.mean_offsets.empty() && g.mean_offsets.size() != n) {
    scope.Issue("mean_offsets", "one offset per path (" + size + ")");
  }
  const bool covariance = !g.covariance.empty();
  if (covariance && (!g.sigmas.empty() || !g.correlation.empty())) {
    scope.Issue("covariance", "either covariance or sigmas and correlation, not both");
    return;
  }
  if (!covariance && (g.sigmas.empty() || g.correlation.empty())) {
    scope.Issue(g.sigmas.empty() ? "sigmas" : "correlation",
                "sigmas and correlation, or covariance; required");
    return;
  }
  if (!covariance && g.sigmas.size() != n) scope.Issue("sigmas", "one sigma per path (" + size + ")");
  const std::string key = covariance ? "covariance" : "correlation";
  const auto& m = covariance ? g.covariance : g.correlation;
  bool square = m.size() == n;
  for (const auto& row : m) square = square && row.size() == n;
  if (!square) {
    scope.Issue(key, "a " + size + " x " + size + " matrix (one row and column per path)");
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (m[i][j] != m[j][i]) {
        scope.Issue(key, "a symmetric matrix (row " + std::to_string(i + 1) + ", column " +
                             std::to_string(j + 1) + " differs from its transpose)");
        return;
      }
    }
    if (!covariance && m[i][i] != 1.0) scope.Issue(key, "a correlation matrix: ones on the diagonal");
    if (covariance && !(m[i][i] > 0.0)) scope.Issue(key, "positive variances on the diagonal");
  }
}

const Schema& PolarSchema() {
  using P = PolarPairSpec;
  static const Schema schema = SchemaOf<P>(
      "[[polar]] table",
      {Key<&P::name>("name", "", "makes <name>.magnitude and <name>.orientation_deg dispersible")
           .Require(kRequired),
       Key<&P::x_path>("x_path", "", "x = magnitude cos(orientation): a problem scalar path")
           .Require(kRequired),
       Key<&P::y_path>("y_path", "", "y = magnitude sin(orientation)").Require(kRequired)},
      {}, [](void* item, ReadScope& scope) { As<P>(item).line = scope.line(); });
  return schema;
}

const Schema& MetricSchema() {
  using M = MonteCarloMetricSpec;
  static const Schema schema = [] {
    std::vector<SchemaKey> keys = metric_keys::MetricKeys<M>("`\"none\"` (the exact peak)");
    keys.push_back(Key<&M::above>("above", "", "limit: P(metric > above) is reported")
                       .Check({Finite()})
                       .DefaultDoc("none"));
    keys.push_back(Key<&M::below>("below", "", "limit: P(metric < below) is reported")
                       .Check({Finite()})
                       .DefaultDoc("none"));
    return SchemaOf<M>("[[metrics]] table", std::move(keys), {}, [](void* item, ReadScope& scope) {
      metric_keys::FinishMetric(As<M>(item), scope);
    });
  }();
  return schema;
}

const Schema& PointSchema() {
  using P = DispersionPointSpec;
  static const Schema schema = SchemaOf<P>(
      "[point] table",
      {Key<&P::enabled>("enabled", "", "report impact_north_m, impact_east_m and their ellipses"),
       Key<&P::end_time_s>("end_time_s", "s", "the point is the last sample with t <= end_time_s")
           .Check({Finite()})
           .DefaultDoc("the terminal event"),
       Key<&P::min_altitude_m>("min_altitude_m", "m",
                               "the point is the last sample with h >= min_altitude_m")
           .Check({Finite()})
           .DefaultDoc("none")});
  return schema;
}

std::string SetProblemFile(void* spec, const InputValue& value) {
  As<MonteCarloSpec>(spec).base_source = std::get<std::string>(value);  // resolved on load
  return "";
}

std::vector<SchemaKey> MonteCarloKeys() {
  using S = MonteCarloSpec;
  return {
      Key<&S::name>("montecarlo.name", "", "name of the study (outputs)")
          .DefaultDoc("the file's folder name"),
      Key<&S::description>("montecarlo.description", "", "free text"),
      CustomKey("montecarlo.problem", StringRule({}, "a problem file"),
                "the base problem file, relative to this file (or an inline [base])", nullptr,
                &SetProblemFile)
          .DefaultDoc("none"),
      Key<&S::base_set>("montecarlo.set", "",
                        "key.path=value entries applied to the base problem (as --set, first)")
          .InputOnly()
          .DefaultDoc("none"),
      Key<&S::samples>("montecarlo.samples", "", "number of samples (--samples)")
          .Check({AtLeast(1)}),
      Key<&S::seed>("montecarlo.seed", "", "Philox4x32-10 key: sample i depends on (seed, i) only")
          .Check({AtLeast(0)}),
      Key<&S::block>("montecarlo.block", "",
                     "samples per work block handed to a thread or rank (0: automatic)")
          .Check({AtLeast(0)}),
      Key<&S::confidence>("montecarlo.confidence", "", "level of every confidence interval")
          .Check({Greater(0.0), Less(1.0)}),
      Key<&S::linear>("montecarlo.linear", "",
                      "also the linear covariance J Sigma J^T at the nominal point (--linear)"),
  };
}

SchemaTable BaseTable() {
  return SubtreeOf<&MonteCarloSpec::base>(
      "base", ProblemSchema(),
      "an inline base problem: every section of a problem file under [base.*]",
      [](void*, const InputNode& node, ReadScope& scope) {
        scope.context().Scratch<const InputNode*>("base") = &node;  // read by the loader
      });
}

Schema BuildMonteCarloSchema() {
  using S = MonteCarloSpec;
  return SchemaOf<S>(
      "montecarlo", MonteCarloKeys(),
      {ArrayOf<&S::dispersed>("dispersed", DispersedSchema(), "a dispersed input"),
       ArrayOf<&S::correlated>("correlated", CorrelatedSchema(), "a jointly normal group"),
       ArrayOf<&S::polar>("polar", PolarSchema(), "a magnitude-orientation pair"),
       ArrayOf<&S::metrics>("metrics", MetricSchema(), "a reported metric")
           .AtLeastOne("with a metric")
           .OrSingleTable(),
       SectionOf<&S::point>("point", PointSchema(), "the event point of the dispersion ellipses"),
       BaseTable()});
}

}  // namespace

const Schema& MonteCarloSchema() {
  static const Schema schema = BuildMonteCarloSchema();
  return schema;
}

std::string FormatResolvedMonteCarlo(const MonteCarloSpec& spec) {
  std::string text = FormatCommentLine(
      "Resolved Monte Carlo study: every key after defaults, --set, --samples and --seed; the "
      "base problem inline.");
  if (!spec.source_file.empty()) text += FormatCommentLine("Read from " + spec.source_file);
  return text + FormatSchemaTables(MonteCarloSchema(), &spec);
}

}  // namespace sixdof
