// Reading montecarlo.toml through its schema (montecarlo_schema.h), then the checks that need
// the base problem: each input's path and nominal value, the distributions' parameters about
// that nominal, the groups' positive definiteness, and paths dispersed twice.

#include "sixdof/montecarlo/load_montecarlo.h"

#include <cmath>
#include <map>

#include "sixdof/core/error.h"
#include "sixdof/core/format_number.h"
#include "sixdof/input/document.h"
#include "sixdof/input/input_file.h"
#include "sixdof/input/schema_reader.h"
#include "sixdof/montecarlo/distributions.h"
#include "sixdof/montecarlo/montecarlo_schema.h"
#include "sixdof/problem/problem_schema.h"
#include "study/study_base.h"

namespace sixdof {
namespace {

constexpr double kDegToRad = 0.017453292519943295;

/// Who writes each problem path, to refuse a path dispersed twice.
class PathOwners {
 public:
  void Claim(const std::string& path, const std::string& owner, ReadScope& scope,
             std::string_view key) {
    const auto [it, inserted] = owners_.emplace(path, owner);
    if (!inserted) scope.Issue(key, "a path not already dispersed (by " + it->second + ")");
  }

 private:
  std::map<std::string, std::string> owners_;
};

/// The polar pair named by "<name>.magnitude" / "<name>.orientation_deg", if any.
const PolarPairSpec* PolarOf(const MonteCarloSpec& spec, const std::string& path) {
  for (const PolarPairSpec& p : spec.polar) {
    if (path == p.name + ".magnitude" || path == p.name + ".orientation_deg") return &p;
  }
  return nullptr;
}

void CheckPolar(MonteCarloSpec& spec, ReadContext& context) {
  std::map<std::string, int> names;
  for (std::size_t i = 0; i < spec.polar.size(); ++i) {
    PolarPairSpec& p = spec.polar[i];
    ReadScope item = ItemScope(context, "polar", i);
    if (p.name.empty() || p.name.find_first_of(".[] ") != std::string::npos) {
      item.Issue("name", "a name without dots, brackets or spaces (asymmetry)");
    } else if (!names.emplace(p.name, 0).second) {
      item.Issue("name", "a name not already used by another [[polar]]");
    }
    const auto x = BasePathValue(spec.base, p.x_path, item, "x_path");
    const auto y = BasePathValue(spec.base, p.y_path, item, "y_path");
    if (x && y) {
      p.nominal_magnitude = std::hypot(*x, *y);
      p.nominal_orientation_deg = std::atan2(*y, *x) / kDegToRad;
    }
  }
}

/// An input's nominal value and its distribution's parameters about it.
void CheckDispersed(MonteCarloSpec& spec, PathOwners& owners, ReadContext& context) {
  for (std::size_t i = 0; i < spec.dispersed.size(); ++i) {
    DispersedInputSpec& d = spec.dispersed[i];
    ReadScope item = ItemScope(context, "dispersed", i);
    if (d.path.empty()) continue;
    const std::string owner = "dispersed[" + std::to_string(i + 1) + "]";
    if (const PolarPairSpec* p = PolarOf(spec, d.path)) {
      d.nominal = d.path.ends_with(".magnitude") ? p->nominal_magnitude : p->nominal_orientation_deg;
      owners.Claim(d.path, owner, item, "path");
    } else {
      const auto value = BasePathValue(spec.base, d.path, item);
      if (!value) continue;
      d.nominal = *value;
      owners.Claim(d.path, owner, item, "path");
      if (d.distribution != DistributionKind::kChoice && !IsRealScalarPath(d.path)) {
        item.Issue("path", "a real-valued path for a " + std::string(ToString(d.distribution)) +
                               " distribution (an integer key takes a choice distribution)");
      }
    }
    if (d.distribution == DistributionKind::kTruncatedNormal && d.sigma && d.lower && d.upper &&
        *d.lower < *d.upper) {
      const std::string why = TruncatedNormalDistribution::CheckParameters(
          d.nominal + d.mean_offset, *d.sigma, *d.lower, *d.upper);
      if (!why.empty() && *d.sigma > 0.0) item.Issue("lower", why);
    }
  }
}

void CheckGroups(MonteCarloSpec& spec, PathOwners& owners, ReadContext& context) {
  for (std::size_t i = 0; i < spec.correlated.size(); ++i) {
    CorrelatedGroupSpec& g = spec.correlated[i];
    ReadScope item = ItemScope(context, "correlated", i);
    g.nominal.assign(g.paths.size(), 0.0);
    bool paths_ok = true;
    for (std::size_t k = 0; k < g.paths.size(); ++k) {
      const auto value = BasePathValue(spec.base, g.paths[k], item, "paths");
      paths_ok = paths_ok && value.has_value();
      if (!value) continue;
      g.nominal[k] = *value;
      if (!IsRealScalarPath(g.paths[k])) item.Issue("paths", "real-valued paths (" + g.paths[k] + ")");
      owners.Claim(g.paths[k], "correlated[" + std::to_string(i + 1) + "]", item, "paths");
    }
    if (!paths_ok) continue;
    const std::vector<std::vector<double>> c = g.Covariance();
    std::vector<double> flat;
    for (const auto& row : c) flat.insert(flat.end(), row.begin(), row.end());
    std::vector<double> lower;
    CholeskyFailure failure;
    if (flat.size() == g.paths.size() * g.paths.size() &&
        !CholeskyFactorize(flat, g.paths.size(), &lower, &failure)) {
      item.Issue(g.covariance.empty() ? "correlation" : "covariance",
                 "a positive definite matrix: " +
                     failure.Message(g.covariance.empty() ? "correlation" : "covariance"));
    }
  }
}

/// A polar pair's coordinates are written by the pair once one of its values is dispersed.
void ClaimPolarCoordinates(const MonteCarloSpec& spec, PathOwners& owners, ReadContext& context) {
  for (std::size_t i = 0; i < spec.polar.size(); ++i) {
    const PolarPairSpec& p = spec.polar[i];
    bool used = false;
    for (const DispersedInputSpec& d : spec.dispersed) used = used || PolarOf(spec, d.path) == &p;
    if (!used) continue;
    ReadScope item = ItemScope(context, "polar", i);
    owners.Claim(p.x_path, "polar[" + std::to_string(i + 1) + "]", item, "x_path");
    owners.Claim(p.y_path, "polar[" + std::to_string(i + 1) + "]", item, "y_path");
  }
}

/// ParseMonteCarlo, or with `given_base` the inputs for that base problem (the file's own base
/// is then not read).
MonteCarloSpec Parse(const std::string& text, const std::string& source_name,
                     const std::vector<std::string>& base_overrides, const ProblemSpec* given_base) {
  const InputDocument document = ParseInputDocument(text, source_name);
  if (document.syntax_issue) throw InputError(*document.syntax_issue);
  MonteCarloSpec spec;
  spec.source_file = source_name;
  spec.name = std::filesystem::path(source_name).parent_path().filename().string();
  ReadContext context(source_name);
  ReadScope scope(context, "", 0);
  ReadTable(MonteCarloSchema(), document.root, &spec, scope);
  if (!scope.Given("montecarlo")) {
    scope.IssueAt(0, "montecarlo", "", "a table [montecarlo] with problem = \"base problem file\"");
  }
  FinishTable(MonteCarloSchema(), &spec, scope);
  if (spec.dispersed.empty() && spec.correlated.empty()) {
    scope.IssueAt(0, "dispersed", "", "at least one [[dispersed]] or [[correlated]] table");
  }
  const std::uintmax_t max_samples = CurrentInputPolicy().max_samples;
  if (spec.samples > 0 && static_cast<std::uintmax_t>(spec.samples) > max_samples) {
    scope.Issue("montecarlo.samples", "at most " + std::to_string(max_samples) +
                                          " samples (--max-samples raises the limit)");
  }
  std::vector<std::string> overrides = spec.base_set;  // the file's, then the command line's
  overrides.insert(overrides.end(), base_overrides.begin(), base_overrides.end());
  bool has_base = given_base != nullptr;
  if (given_base != nullptr) {
    spec.base = *given_base;
  } else {
    has_base = LoadStudyBase("montecarlo", scope.context().Scratch<const InputNode*>("base"), overrides,
                             &spec.base_source, &spec.base, scope);
  }
  if (has_base) {
    PathOwners owners;
    CheckPolar(spec, context);
    CheckDispersed(spec, owners, context);
    ClaimPolarCoordinates(spec, owners, context);
    CheckGroups(spec, owners, context);
  }
  ThrowIfIssues(context);
  return spec;
}

}  // namespace

MonteCarloSpec ParseMonteCarlo(const std::string& text, const std::string& source_name,
                               const std::vector<std::string>& base_overrides) {
  return Parse(text, source_name, base_overrides, nullptr);
}

MonteCarloSpec LoadDispersedInputs(const std::filesystem::path& file, const ProblemSpec& base) {
  return Parse(ReadInputFile(file, "Monte Carlo file"), file.string(), {}, &base);
}

MonteCarloSpec LoadMonteCarlo(const std::filesystem::path& file,
                              const std::vector<std::string>& base_overrides) {
  return ParseMonteCarlo(ReadInputFile(file, "Monte Carlo file"), file.string(), base_overrides);
}

}  // namespace sixdof
