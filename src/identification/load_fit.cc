// The fit file: its registry (the data tables of problems/fit/README.md's key tables), the
// checks that need the flights' problems and measurements, and the resolved copy. Read by
// the generic reader of input/schema_reader.h.

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <set>

#include "sixdof/core/error.h"
#include "sixdof/core/format_number.h"
#include "sixdof/identification/fit_schema.h"
#include "sixdof/input/document.h"
#include "sixdof/input/input_file.h"
#include "sixdof/input/schema_builders.h"
#include "sixdof/input/schema_reader.h"
#include "sixdof/input/schema_writer.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/problem/table_paths.h"
#include "sixdof/problem/validate_problem.h"

namespace sixdof {
namespace {

using namespace std::string_view_literals;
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
         Key<&P::upper>("upper", "", "upper bound").Check({Finite()})},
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

// --- checks that need the flights -------------------------------------------------------

bool IsFileName(std::string_view name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

void CheckTimes(const FitFlight& f) {
  const double t0 = f.problem.initial.time_s;
  const double t1 = f.problem.termination.time_s;
  const MeasurementSet& m = f.measurements;
  for (std::size_t r = 0; r < m.time_s.size(); ++r) {
    if (m.time_s[r] < t0 || m.time_s[r] > t1) {
      throw InputError(InputIssue{m.source, "time_s", m.lines[r], FormatNumber(m.time_s[r]),
                                  "a time within the flight of " + f.problem_file + ", from " +
                                      FormatNumber(t0) + " to " + FormatNumber(t1) + " s"});
    }
  }
}

/// A flight's problem (its file or inline [flight.base]), validated, and its measurements.
void LoadFlight(FlightInput& in, const std::filesystem::path& base_dir, ReadScope& item) {
  FitFlight& f = in.flight;
  const std::string& file = item.context().file();
  if (in.base != nullptr) {
    f.problem = ReadProblemTree(*in.base, file, in.set, item.Path("base."));
    f.problem_file = file + " [" + item.Path("base") + "]";
    ValidateProblemTree(f.problem, item.Path("base."));
  } else {
    f.problem = LoadProblem(base_dir / f.problem_file, in.set);
    ValidateProblem(f.problem);
  }
  f.measurements = ReadMeasurements(base_dir / f.measurements_file);
  CheckTimes(f);
}

/// Names, sigma tables ([sigma] under each flight's own), problems and measurements.
void LoadFlights(FitFileInput& in, const std::filesystem::path& base_dir, ReadContext& context) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < in.flights.size(); ++i) {
    ReadScope item = ItemScope(context, "flight", i);
    FlightInput& flight = in.flights[i];
    FitFlight& f = flight.flight;
    if (!item.Given("name")) f.name = "flight_" + std::to_string(i + 1);
    if (!IsFileName(f.name)) {
      item.Issue("name", "a name of letters, digits, '_', '-' and '.' (it names an output folder)",
                 QuoteTomlString(f.name));
    } else if (!names.insert(f.name).second) {
      item.Issue("name", "a name no other flight has", QuoteTomlString(f.name));
    }
    SigmaTable sigma = in.sigma;
    for (const auto& [name, value] : f.sigma) sigma[name] = value;
    f.sigma = std::move(sigma);
    if (flight.base != nullptr && item.Given("problem")) {
      item.Issue("problem", "either problem or an inline [flight.base] problem, not both");
      continue;
    }
    if ((flight.base == nullptr && f.problem_file.empty()) || f.measurements_file.empty()) continue;
    try {
      LoadFlight(flight, base_dir, item);
    } catch (const InputError& e) {
      for (const InputIssue& issue : e.issues()) context.AddIssue(issue);
      continue;
    }
    in.spec.flights.push_back(std::move(f));
  }
}

/// Real-valued problem paths, each in one [[parameter]] only.
void CheckParameterPaths(const FitSpec& spec, ReadContext& context) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    ReadScope item = ItemScope(context, "parameter", i);
    for (const std::string& path : spec.parameters[i].paths) {
      if (!IsRealScalarPath(path)) {
        std::string expected =
            "a real-valued problem path (a [section] key, <table>.scale, <table>.constant or "
            "<table>.values[k])";
        if (const auto near = NearestName(path, NumericScalarPaths())) {
          expected += "; did you mean " + std::string(*near) + "?";
        }
        item.Issue("path", expected, QuoteTomlString(path));
      } else if (!seen.insert(path).second) {
        item.Issue("path", "a path no other [[parameter]] has", QuoteTomlString(path));
      }
    }
  }
}

/// A parameter's initial values (from the problems where not given), within its bounds.
void CheckInitialValues(FitParameter& p, const std::vector<FitFlight>& flights, ReadScope& item) {
  const std::size_t n_flights = flights.size();
  if (p.initial.size() > 1 && p.initial.size() != n_flights) {
    item.Issue("initial", "one initial value per flight (" + std::to_string(n_flights) + ")",
               std::to_string(p.initial.size()) + " values");
    return;
  }
  if (p.initial.empty()) {
    for (const FitFlight& f : flights) {
      const auto v = GetScalar(f.problem, p.paths.front());
      if (!v) {
        item.Issue("initial", "an initial value (" + f.problem_file + " does not set " +
                                  p.paths.front() + ")");
        return;
      }
      p.initial.push_back(*v);
    }
    const bool differ = std::any_of(p.initial.begin(), p.initial.end(),
                                    [&](double v) { return v != p.initial[0]; });
    if (!p.per_flight && differ) {
      item.Issue("initial", "an initial value: the flights' problems give different values of "
                            "this shared parameter");
      return;
    }
    if (!p.per_flight) p.initial.resize(1);
  }
  for (double v : p.initial) {
    if ((p.lower && v < *p.lower) || (p.upper && v > *p.upper)) {
      item.Issue("initial", "an initial value within the bounds [" +
                                (p.lower ? FormatDouble(*p.lower) : "-inf") + ", " +
                                (p.upper ? FormatDouble(*p.upper) : "inf") + "]",
                 FormatDouble(v));
    }
  }
}

/// Every problem uses every parameter that applies to it (a path it does not use would have
/// no effect).
void CheckParametersUsed(const FitSpec& spec, ReadContext& context) {
  for (const FitFlight& f : spec.flights) {
    const std::size_t i = static_cast<std::size_t>(&f - spec.flights.data());
    ParameterSeeds<double> seeds;
    std::map<std::string, std::size_t> owner;
    for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
      const FitParameter& p = spec.parameters[k];
      for (const std::string& path : p.paths) {
        seeds[path] = p.initial[p.initial.size() == 1 ? 0 : i];
        owner[path] = k;
      }
    }
    try {
      (void)BuildScenario<double>(f.problem, seeds);
    } catch (const InputError& e) {
      for (const InputIssue& issue : e.issues()) {
        const auto it = owner.find(issue.key_path);
        if (it == owner.end()) {
          context.AddIssue(issue);
          continue;
        }
        ItemScope(context, "parameter", it->second)
            .Issue("path", "a path that flight " + f.name + "'s problem (" + f.problem_file +
                               ") uses: " + issue.expected,
                   QuoteTomlString(issue.key_path));
      }
    }
  }
}

std::string DefaultName(const std::string& source) {
  const std::filesystem::path p(source);
  return p.filename() == "fit.toml" && p.has_parent_path() && !p.parent_path().filename().empty()
             ? p.parent_path().filename().string()
             : p.stem().string();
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

std::string EstimateName(const FitParameter& parameter, const std::string& flight) {
  return parameter.per_flight ? parameter.path + "@" + flight : parameter.path;
}

FitSpec LoadFitFile(const std::filesystem::path& file) {
  return ParseFitFile(ReadInputFile(file, "fit file"), file.string(), file.parent_path());
}

FitSpec ParseFitFile(std::string_view toml_text, const std::string& source_name,
                     const std::filesystem::path& base_dir) {
  const InputDocument document = ParseInputDocument(toml_text, source_name);
  if (document.syntax_issue) throw InputError(*document.syntax_issue);
  FitFileInput in;
  in.spec.source_file = source_name;
  ReadContext context(source_name);
  ReadScope scope(context, "", 0);
  ReadTable(FitSchema(), document.root, &in, scope);
  FinishTable(FitSchema(), &in, scope);
  LoadFlights(in, base_dir, context);
  CheckParameterPaths(in.spec, context);
  if (context.issues().empty()) {
    for (std::size_t i = 0; i < in.spec.parameters.size(); ++i) {
      ReadScope item = ItemScope(context, "parameter", i);
      CheckInitialValues(in.spec.parameters[i], in.spec.flights, item);
    }
  }
  if (context.issues().empty()) CheckParametersUsed(in.spec, context);
  ThrowIfIssues(context);
  if (in.spec.name.empty()) in.spec.name = DefaultName(source_name);
  return std::move(in.spec);
}

}  // namespace sixdof
