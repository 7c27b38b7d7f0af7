// The fit file's registry (the data tables of problems/fit/README.md's key tables) and its
// resolved copy. Read by the generic reader of input/schema_reader.h (load_fit.cc).

#include <array>

#include "sixdof/identification/fit_schema.h"
#include "sixdof/input/schema_builders.h"
#include "sixdof/input/schema_reader.h"
#include "sixdof/input/schema_writer.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/problem/table_paths.h"
#include "identification/fit_file_input.h"

namespace sixdof {
namespace {

using namespace std::string_view_literals;
using internal::FitFileInput;
using internal::FlightInput;
using internal::SigmaTable;

constexpr std::array kSolvers = {std::pair{"levenberg_marquardt"sv, FitSolver::kLevenbergMarquardt},
                                 std::pair{"dogleg"sv, FitSolver::kDogleg}};
constexpr std::array kLosses = {std::pair{"none"sv, RobustLoss::kNone},
                                std::pair{"huber"sv, RobustLoss::kHuber},
                                std::pair{"cauchy"sv, RobustLoss::kCauchy}};

// --- the registry ------------------------------------------------------------------------

/// An open table of observable = sigma; `Table` gives the map inside the object.
template <SigmaTable& (*Table)(void*), const SigmaTable& (*View)(const void*)>
SchemaTable SigmaTableOf(std::string path, std::string_view doc) {
  SchemaTable table;
  table.path = std::move(path);
  table.kind = TableKind::kOpen;
  table.doc = doc;
  table.value.checks = {Finite(), Greater(0.0)};
  table.value.description = "a standard deviation > 0 in the column's unit";
  table.names = &ObservableColumnNames;
  table.names_doc = "an observable (a trajectory.csv column other than time_s and step_s)";
  table.set_entry = [](void* object, const std::string& name, const InputValue& value, int) {
    Table(object)[name] = std::get<double>(value);
    return std::string();
  };
  table.entries = [](const void* object) {
    std::vector<std::pair<std::string, InputValue>> entries;
    for (const auto& [name, sigma] : View(object)) entries.emplace_back(name, sigma);
    return entries;
  };
  return table;
}

SigmaTable& FileSigma(void* o) { return As<FitFileInput>(o).sigma; }
const SigmaTable& FileSigmaView(const void* o) { return As<FitFileInput>(o).sigma; }
SigmaTable& FlightSigma(void* o) { return As<FlightInput>(o).flight.sigma; }
const SigmaTable& FlightSigmaView(const void* o) { return As<FlightInput>(o).flight.sigma; }

SchemaTable FlightBaseTable() {
  return SubtreeOf<&FlightInput::flight, &FitFlight::problem>(
      "base", ProblemSchema(),
      "the flight's problem inline: every section of a problem file under [flight.base.*]",
      [](void* flight, const InputNode& node, ReadScope&) {
        As<FlightInput>(flight).base = &node;
      });
}

bool NoInlineBase(const FlightInput& flight) { return flight.base == nullptr; }

const Schema& FlightSchema() {
  using F = FlightInput;
  using FF = FitFlight;
  static const Schema schema = SchemaOf<F>(
      "[[flight]] table",
      {Key<&F::flight, &FF::name>("name", "", "names the flight's output folder")
           .DefaultDoc("flight_N, N its position from 1"),
       Key<&F::flight, &FF::problem_file>("problem", "", "its problem file, relative to this file")
           .Describe("a problem file (TOML)")
           .Require({&RequirementOf<F, &NoInlineBase>, "without an inline [flight.base]"})
           .InputOnly(),
       Key<&F::flight, &FF::measurements_file>("measurements", "",
                                               "its measurement file (CSV), relative to this file")
           .Describe("a measurement file (CSV)")
           .Require(kRequired),
       Key<&F::set>("set", "", "--set overrides of this flight's problem")
           .Describe("an array of \"key.path=value\" strings (as --set)")
           .DefaultDoc("none")
           .InputOnly()},
      {SigmaTableOf<&FlightSigma, &FlightSigmaView>("sigma", "sigma per observable, over [sigma]"),
       FlightBaseTable()});
  return schema;
}

InputValue GetPaths(const void* p) { return As<FitParameter>(p).paths; }

std::string SetPaths(void* object, const InputValue& value) {
  FitParameter& p = As<FitParameter>(object);
  p.paths = std::get<std::vector<std::string>>(value);
  if (p.paths.empty()) return "at least one problem path";
  p.path.clear();
  for (const std::string& path : p.paths) p.path += (p.path.empty() ? "" : "=") + path;
  return "";
}

void FinishParameter(void* object, ReadScope& scope) {
  FitParameter& p = As<FitParameter>(object);
  p.line = scope.line();
  if (p.initial.size() > 1 && !p.per_flight) {
    scope.Issue("initial",
                "a number, or (with per_flight = true) an array of numbers, one per flight");
  }
  if (p.lower && p.upper && !(*p.lower < *p.upper)) {
    scope.Issue("upper", "an upper bound greater than lower = " + FormatDouble(*p.lower));
  }
}

const Schema& ParameterSchema() {
  using P = FitParameter;
  static const Schema schema = [] {
    ValueRule paths;
    paths.kind = ValueKind::kStringOrList;
    paths.description = "a problem path, or an array of paths that share one value";
    return SchemaOf<P>(
        "[[parameter]] table",
        {CustomKey("path", paths,
                   "a real-valued problem path (as --set), or paths tied to one value", &GetPaths,
                   &SetPaths)
             .Require(kRequired),
         Key<&P::per_flight>("per_flight", "", "one estimate per flight (e.g. initial states)"),
         Key<&P::initial>("initial", "", "initial value; per flight: an array allowed")
             .Kind(ValueKind::kNumberOrList)
             .DefaultDoc("the problems' value"),
         Key<&P::lower>("lower", "", "lower bound").Check({Finite()}),
         Key<&P::upper>("upper", "", "upper bound").Check({Finite()}),
         Key<&P::max_std_error>("max_std_error", "",
                                "identifiability: largest standard error, parameter units")
             .Check({Finite(), Greater(0.0)})
             .DefaultDoc("fit.max_relative_std_error of the estimate")},
        {}, &FinishParameter);
  }();
  return schema;
}

std::vector<SchemaKey> FitKeys() {
  using I = FitFileInput;
  using O = FitOptions;
  const std::vector<ValueCheck> count = {AtLeast(0), AtMost(1000000)};
  const std::vector<ValueCheck> positive = {Finite(), Greater(0.0)};
  return {
      Key<&I::spec, &FitSpec::name>("fit.name", "", "name of the fit (outputs)")
          .DefaultDoc("the folder of a file named fit.toml, else its stem"),
      Key<&I::spec, &FitSpec::description>("fit.description", "", "free text"),
      EnumKey<&kSolvers, &I::spec, &FitSpec::options, &O::solver>(
          "fit.solver", "Ceres' trust-region strategy"),
      Key<&I::spec, &FitSpec::options, &O::max_iterations>(
          "fit.max_iterations", "", "0: evaluate at the initial values only")
          .Check(count),
      Key<&I::spec, &FitSpec::options, &O::function_tolerance>(
          "fit.function_tolerance", "", "Ceres: |delta cost| / cost, on the scaled variables")
          .Check(positive),
      Key<&I::spec, &FitSpec::options, &O::gradient_tolerance>(
          "fit.gradient_tolerance", "", "Ceres: largest projected gradient component")
          .Check(positive),
      Key<&I::spec, &FitSpec::options, &O::parameter_tolerance>(
          "fit.parameter_tolerance", "", "Ceres: |delta x| / (|x| + tol)")
          .Check(positive),
      EnumKey<&kLosses, &I::spec, &FitSpec::options, &O::loss>(
          "fit.loss", "robust loss on each normalized residual"),
      Key<&I::spec, &FitSpec::options, &O::loss_scale>("fit.loss_scale", "sigma",
                                                        "the loss's scale a, in units of sigma")
          .Check(positive),
      Key<&I::spec, &FitSpec::options, &O::sigma_iterations>(
          "fit.sigma_iterations", "", "solves at most when some sigma is estimated")
          .Check({AtLeast(1), AtMost(1000000)}),
      Key<&I::spec, &FitSpec::options, &O::num_threads>(
          "fit.threads", "", "Ceres threads (1: bit-for-bit reproducible)")
          .Check({AtLeast(1), AtMost(1000000)}),
      Key<&I::spec, &FitSpec::options, &O::max_relative_std_error>(
          "fit.max_relative_std_error", "",
          "identifiability: largest standard error / |estimate| (0: not checked)")
          .Check({Finite(), AtLeast(0.0)}),
      Key<&I::spec, &FitSpec::options, &O::max_correlation>(
          "fit.max_correlation", "", "identifiability: largest |correlation| of two estimates (1: not checked)")
          .Check({Finite(), Greater(0.0), AtMost(1.0)}),
      Key<&I::spec, &FitSpec::options, &O::strict_identifiability>(
          "fit.strict_identifiability", "", "a poorly identified estimate is a failure (exit 3)"),
  };
}

Schema BuildFitSchema() {
  using I = FitFileInput;
  return SchemaOf<I>(
      "fit", FitKeys(),
      {SigmaTableOf<&FileSigma, &FileSigmaView>("sigma", "sigma per observable"),
       ArrayOf<&I::flights>("flight", FlightSchema(), "one flight")
           .AtLeastOne("with problem and measurements"),
       ArrayOf<&I::spec, &FitSpec::parameters>("parameter", ParameterSchema(), "one estimate")
           .AtLeastOne("with a path")});
}

/// The view FormatResolvedFit writes and DifferingFitPaths compares.
FitFileInput Resolved(const FitSpec& spec) {
  FitFileInput in;
  in.spec = spec;
  in.spec.flights.clear();
  for (const FitFlight& f : spec.flights) {
    FlightInput flight{f, {}, nullptr};
    if (!f.measurements.source.empty()) {
      flight.flight.measurements_file =
          std::filesystem::absolute(f.measurements.source).lexically_normal().string();
    }
    in.flights.push_back(std::move(flight));
  }
  return in;
}

}  // namespace

const Schema& FitSchema() {
  static const Schema schema = BuildFitSchema();
  return schema;
}

std::string FormatResolvedFit(const FitSpec& spec) {
  std::string text = FormatCommentLine(
      "Resolved fit: every key after defaults; each flight's problem inline (--set applied).");
  if (!spec.source_file.empty()) text += FormatCommentLine("Read from " + spec.source_file);
  const FitFileInput in = Resolved(spec);
  return text + FormatSchemaTables(FitSchema(), &in);
}

std::vector<std::string> DifferingFitPaths(const FitSpec& a, const FitSpec& b) {
  const FitFileInput x = Resolved(a);
  const FitFileInput y = Resolved(b);
  return DifferingPaths(FitSchema(), &x, &y);
}

const char* ToString(FitSolver solver) {
  return solver == FitSolver::kDogleg ? "dogleg" : "levenberg_marquardt";
}

const char* ToString(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::kHuber: return "huber";
    case RobustLoss::kCauchy: return "cauchy";
    default: return "none";
  }
}

}  // namespace sixdof
