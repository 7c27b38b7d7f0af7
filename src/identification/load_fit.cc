// The fit file's loader: the generic reader with the fit schema (fit_schema.cc), then the
// checks that need the flights' problems and measurements.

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
#include "identification/fit_file_input.h"

namespace sixdof {
namespace {

using internal::FitFileInput;
using internal::FlightInput;
using internal::SigmaTable;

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

/// A flight's problem (its file or inline [flight.base]), validated, and its measurements
/// (LoadFlight's work).
void LoadFlightProblem(FlightInput& in, const std::filesystem::path& base_dir, ReadScope& item) {
  FitFlight& f = in.flight;
  const std::string& file = item.context().file();
  // References resolve in base_dir (the fit file's folder when read from a file).
  const std::filesystem::path referring = base_dir / std::filesystem::path(file).filename();
  if (in.base != nullptr) {
    f.problem = ReadProblemTree(*in.base, file, in.set, item.Path("base."));
    f.problem_file = file + " [" + item.Path("base") + "]";
    ValidateProblemTree(f.problem, item.Path("base."));
  } else {
    const ResolvedReference problem = ResolveInputReference(referring, f.problem_file);
    if (problem.refused) {
      item.Issue("problem", *problem.refused, QuoteTomlString(f.problem_file));
      return;
    }
    f.problem = LoadProblem(problem.path, in.set);
    ValidateProblem(f.problem);
  }
  const ResolvedReference measurements = ResolveInputReference(referring, f.measurements_file);
  if (measurements.refused) {
    item.Issue("measurements", *measurements.refused, QuoteTomlString(f.measurements_file));
    return;
  }
  f.measurements = ReadMeasurements(measurements.path);
  CheckTimes(f);
}

/// Issues of a flight's `set` entries name the fit file, the line of `set` and the entry
/// (`flight[1].set: vehicle.mass_kg = -1.0`), not the command line's --set.
InputError LocateSetIssues(const InputError& e, const ReadScope& item) {
  std::vector<InputIssue> issues = e.issues();
  for (InputIssue& issue : issues) {
    if (!issue.file.empty() || !issue.key_path.starts_with(kSetIssuePrefix)) continue;
    issue.file = item.context().file();
    issue.line = item.LineOf("set");
    issue.key_path = item.Path("set") + ": " + issue.key_path.substr(kSetIssuePrefix.size());
  }
  return InputError(std::move(issues));
}

/// LoadFlightProblem, with the issues of the flight's `set` entries located in the fit file.
void LoadFlight(FlightInput& in, const std::filesystem::path& base_dir, ReadScope& item) {
  try {
    LoadFlightProblem(in, base_dir, item);
  } catch (const InputError& e) {
    if (in.set.empty()) throw;
    throw LocateSetIssues(e, item);
  }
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

}  // namespace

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
