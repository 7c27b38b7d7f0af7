// The fit-file reader (the identification layer's only toml++ user).

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>

#include "sixdof/core/error.h"
#include "sixdof/core/format_number.h"
#include "sixdof/identification/fit_spec.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/problem/table_paths.h"
#include "sixdof/problem/validate_problem.h"

namespace sixdof {
namespace {

const std::vector<std::string_view> kTopLevel = {"fit", "sigma", "flight", "parameter"};
const std::vector<std::string_view> kFitKeys = {
    "name", "description", "solver", "max_iterations", "function_tolerance",
    "gradient_tolerance", "parameter_tolerance", "loss", "loss_scale", "sigma_iterations",
    "threads"};
const std::vector<std::string_view> kFlightKeys = {"name", "problem", "measurements", "sigma", "set"};
const std::vector<std::string_view> kParameterKeys = {"path", "per_flight", "initial", "lower", "upper"};

int LineOf(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

std::string Render(const toml::node& node) {
  if (const auto* s = node.as_string()) return QuoteTomlString(s->get());
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return FormatDouble(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (node.is_array()) return "[...]";
  if (node.is_table()) return "{...}";
  return "(a date or time)";
}

std::optional<double> NumberOf(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) return f->get();
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}

bool IsRealScalarPath(std::string_view path) {
  if (IsTableScalarPath(path)) return true;
  const KeyInfo* key = FindKey(path);
  return key != nullptr && key->rule.kind == ValueKind::kNumber;
}

bool IsFileName(std::string_view name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

class FitReader {
 public:
  FitReader(std::string source, std::filesystem::path base_dir)
      : source_(std::move(source)), base_dir_(std::move(base_dir)) {
    spec_.source_file = source_;
  }

  FitSpec Read(std::string_view text) {
    toml::table root;
    try {
      root = toml::parse(text, std::string_view(source_));
    } catch (const toml::parse_error& e) {
      Add(static_cast<int>(e.source().begin.line), "", "",
          "valid TOML: " + std::string(e.description()) + " (column " +
              std::to_string(e.source().begin.column) + ")");
      Throw();
    }
    CheckKeys(root, "", kTopLevel);
    if (const auto* fit = root.get("fit")) ReadFitSection(*fit);
    if (const auto* sigma = root.get("sigma")) ReadSigma(*sigma, "sigma", &global_sigma_);
    ReadFlights(root.get("flight"));
    ReadParameters(root.get("parameter"));
    if (issues_.empty()) CheckParameters();
    Throw();
    if (spec_.name.empty()) {
      const std::filesystem::path p(source_);
      spec_.name = p.filename() == "fit.toml" && p.has_parent_path() &&
                           !p.parent_path().filename().empty()
                       ? p.parent_path().filename().string()
                       : p.stem().string();
    }
    return std::move(spec_);
  }

 private:
  void Add(int line, std::string key, std::string value, std::string expected) {
    issues_.push_back({source_, std::move(key), line, std::move(value), std::move(expected)});
  }
  void Throw() {
    if (!issues_.empty()) throw InputError(std::move(issues_));
  }

  void CheckKeys(const toml::table& table, const std::string& prefix,
                 const std::vector<std::string_view>& known) {
    for (auto&& [key, node] : table) {
      if (std::find(known.begin(), known.end(), key.str()) != known.end()) continue;
      std::string expected = "one of: ";
      for (std::size_t i = 0; i < known.size(); ++i) expected += (i ? ", " : "") + std::string(known[i]);
      if (const auto near = NearestName(key.str(), known)) expected += "; did you mean " + std::string(*near) + "?";
      Add(static_cast<int>(key.source().begin.line), prefix + std::string(key.str()), Render(node), expected);
    }
  }

  template <typename Fn>
  void WithString(const toml::table& t, std::string_view key, const std::string& path,
                  const std::vector<std::string_view>& allowed, Fn&& store) {
    const toml::node* node = t.get(key);
    if (node == nullptr) return;
    const auto* s = node->as_string();
    if (s == nullptr || (!allowed.empty() &&
                         std::find(allowed.begin(), allowed.end(), s->get()) == allowed.end())) {
      std::string expected = "a string";
      if (!allowed.empty()) {
        expected = "one of ";
        for (std::size_t i = 0; i < allowed.size(); ++i) expected += (i ? ", \"" : "\"") + std::string(allowed[i]) + "\"";
      }
      Add(LineOf(*node), path, Render(*node), expected);
      return;
    }
    store(s->get());
  }

  void WithNumber(const toml::table& t, std::string_view key, const std::string& path,
                  bool positive, double* out) {
    const toml::node* node = t.get(key);
    if (node == nullptr) return;
    const auto v = NumberOf(*node);
    if (!v || !std::isfinite(*v) || (positive && !(*v > 0.0))) {
      Add(LineOf(*node), path, Render(*node), positive ? "a number > 0" : "a finite number");
      return;
    }
    *out = *v;
  }

  void WithInteger(const toml::table& t, std::string_view key, const std::string& path, int min,
                   int* out) {
    const toml::node* node = t.get(key);
    if (node == nullptr) return;
    const auto* i = node->as_integer();
    if (i == nullptr || i->get() < min || i->get() > 1000000) {
      Add(LineOf(*node), path, Render(*node), "an integer from " + std::to_string(min) + " to 1000000");
      return;
    }
    *out = static_cast<int>(i->get());
  }

  void ReadFitSection(const toml::node& node) {
    const auto* t = node.as_table();
    if (t == nullptr) return Add(LineOf(node), "fit", Render(node), "a table [fit]");
    CheckKeys(*t, "fit.", kFitKeys);
    FitOptions& o = spec_.options;
    WithString(*t, "name", "fit.name", {}, [&](const std::string& s) { spec_.name = s; });
    WithString(*t, "description", "fit.description", {}, [&](const std::string& s) { spec_.description = s; });
    WithString(*t, "solver", "fit.solver", {"levenberg_marquardt", "dogleg"}, [&](const std::string& s) {
      o.solver = s == "dogleg" ? FitSolver::kDogleg : FitSolver::kLevenbergMarquardt;
    });
    WithString(*t, "loss", "fit.loss", {"none", "huber", "cauchy"}, [&](const std::string& s) {
      o.loss = s == "huber" ? RobustLoss::kHuber : s == "cauchy" ? RobustLoss::kCauchy : RobustLoss::kNone;
    });
    WithInteger(*t, "max_iterations", "fit.max_iterations", 0, &o.max_iterations);
    WithInteger(*t, "sigma_iterations", "fit.sigma_iterations", 1, &o.sigma_iterations);
    WithInteger(*t, "threads", "fit.threads", 1, &o.num_threads);
    WithNumber(*t, "function_tolerance", "fit.function_tolerance", true, &o.function_tolerance);
    WithNumber(*t, "gradient_tolerance", "fit.gradient_tolerance", true, &o.gradient_tolerance);
    WithNumber(*t, "parameter_tolerance", "fit.parameter_tolerance", true, &o.parameter_tolerance);
    WithNumber(*t, "loss_scale", "fit.loss_scale", true, &o.loss_scale);
  }

  void ReadSigma(const toml::node& node, const std::string& path,
                 std::map<std::string, double, std::less<>>* out) {
    const auto* t = node.as_table();
    if (t == nullptr) return Add(LineOf(node), path, Render(node), "a table of observable = sigma");
    const std::vector<std::string_view> names = ObservableColumnNames();
    for (auto&& [key, value] : *t) {
      const std::string name(key.str());
      const int line = static_cast<int>(key.source().begin.line);
      if (!IsObservableColumn(name)) {
        std::string expected = "an observable (a trajectory.csv column other than time_s and step_s)";
        if (const auto near = NearestName(name, names)) expected += "; did you mean " + std::string(*near) + "?";
        Add(line, path + "." + name, Render(value), expected);
        continue;
      }
      const auto v = NumberOf(value);
      if (!v || !std::isfinite(*v) || !(*v > 0.0)) {
        Add(line, path + "." + name, Render(value), "a standard deviation > 0 in the column's unit");
        continue;
      }
      (*out)[name] = *v;
    }
  }

  void ReadFlights(const toml::node* node) {
    const toml::array* flights = node ? node->as_array() : nullptr;
    if (flights == nullptr || flights->empty() || !flights->is_array_of_tables()) {
      Add(node ? LineOf(*node) : 0, "flight", node ? Render(*node) : "",
          "one or more [[flight]] tables with problem and measurements");
      return;
    }
    std::set<std::string> names;
    for (std::size_t i = 0; i < flights->size(); ++i) {
      const toml::table& t = *flights->get(i)->as_table();
      const int line = LineOf(t);
      const std::string prefix = "flight[" + std::to_string(i) + "].";
      CheckKeys(t, prefix, kFlightKeys);
      FitFlight f;
      f.name = "flight_" + std::to_string(i + 1);
      WithString(t, "name", prefix + "name", {}, [&](const std::string& s) { f.name = s; });
      if (!IsFileName(f.name)) {
        Add(line, prefix + "name", QuoteTomlString(f.name), "a name of letters, digits, '_', '-' and '.' (it names an output folder)");
      } else if (!names.insert(f.name).second) {
        Add(line, prefix + "name", QuoteTomlString(f.name), "a name no other flight has");
      }
      WithString(t, "problem", prefix + "problem", {}, [&](const std::string& s) { f.problem_file = s; });
      WithString(t, "measurements", prefix + "measurements", {}, [&](const std::string& s) { f.measurements_file = s; });
      std::vector<std::string> overrides;
      if (const toml::node* set = t.get("set")) {
        const auto* a = set->as_array();
        if (a == nullptr || !std::all_of(a->begin(), a->end(), [](const toml::node& n) { return n.is_string(); })) {
          Add(LineOf(*set), prefix + "set", Render(*set), "an array of \"key.path=value\" strings (as --set)");
        } else {
          for (const toml::node& n : *a) overrides.push_back(n.as_string()->get());
        }
      }
      f.sigma = global_sigma_;
      if (const toml::node* sigma = t.get("sigma")) ReadSigma(*sigma, prefix + "sigma", &f.sigma);
      if (f.problem_file.empty()) Add(line, prefix + "problem", "", "a problem file (TOML); required");
      if (f.measurements_file.empty()) Add(line, prefix + "measurements", "", "a measurement file (CSV); required");
      if (f.problem_file.empty() || f.measurements_file.empty()) continue;
      try {
        f.problem = LoadProblem(base_dir_ / f.problem_file, overrides);
        ValidateProblem(f.problem);
        f.measurements = ReadMeasurements(base_dir_ / f.measurements_file);
        CheckTimes(f);
      } catch (const InputError& e) {
        issues_.insert(issues_.end(), e.issues().begin(), e.issues().end());
        continue;
      }
      spec_.flights.push_back(std::move(f));
    }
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

  void ReadParameters(const toml::node* node) {
    const toml::array* parameters = node ? node->as_array() : nullptr;
    if (parameters == nullptr || parameters->empty() || !parameters->is_array_of_tables()) {
      Add(node ? LineOf(*node) : 0, "parameter", node ? Render(*node) : "",
          "one or more [[parameter]] tables with a path");
      return;
    }
    std::set<std::string> paths;
    for (std::size_t i = 0; i < parameters->size(); ++i) {
      const toml::table& t = *parameters->get(i)->as_table();
      const std::string prefix = "parameter[" + std::to_string(i) + "].";
      CheckKeys(t, prefix, kParameterKeys);
      FitParameter p;
      p.line = LineOf(t);
      const toml::node* path_node = t.get("path");
      if (path_node != nullptr && path_node->is_string()) {
        p.paths.push_back(path_node->as_string()->get());
      } else if (const auto* a = path_node ? path_node->as_array() : nullptr) {
        for (const toml::node& e : *a) {
          if (e.is_string()) p.paths.push_back(e.as_string()->get());
        }
        if (p.paths.size() != a->size()) p.paths.clear();
      }
      if (p.paths.empty()) {
        Add(path_node ? LineOf(*path_node) : p.line, prefix + "path", path_node ? Render(*path_node) : "",
            "a numeric problem path such as \"aero.drag_coefficient\", or an array of paths that "
            "share one value; required");
        continue;
      }
      bool ok = true;
      for (const std::string& path : p.paths) {
        if (!IsRealScalarPath(path)) {
          std::string expected = "a real-valued problem path (a [section] key, <table>.scale, "
                                 "<table>.constant or <table>.values[k])";
          const auto numeric = NumericScalarPaths();
          if (const auto near = NearestName(path, numeric)) expected += "; did you mean " + std::string(*near) + "?";
          Add(p.line, prefix + "path", QuoteTomlString(path), expected);
          ok = false;
        } else if (!paths.insert(path).second) {
          Add(p.line, prefix + "path", QuoteTomlString(path), "a path no other [[parameter]] has");
          ok = false;
        }
        p.path += (p.path.empty() ? "" : "=") + path;
      }
      if (!ok) continue;
      if (const toml::node* n = t.get("per_flight")) {
        if (const auto* b = n->as_boolean()) p.per_flight = b->get();
        else Add(LineOf(*n), prefix + "per_flight", Render(*n), "true or false");
      }
      if (const toml::node* n = t.get("initial")) {
        if (const auto v = NumberOf(*n)) {
          p.initial = {*v};
        } else if (const auto* a = n->as_array()) {
          for (const toml::node& e : *a) {
            const auto ev = NumberOf(e);
            if (!ev) break;
            p.initial.push_back(*ev);
          }
          if (p.initial.size() != a->size() || !p.per_flight) {
            Add(LineOf(*n), prefix + "initial", Render(*n),
                "a number, or (with per_flight = true) an array of numbers, one per flight");
            p.initial.clear();
          }
        } else {
          Add(LineOf(*n), prefix + "initial", Render(*n), "a number or an array of numbers");
        }
      }
      double bound = 0.0;
      if (t.get("lower")) {
        WithNumber(t, "lower", prefix + "lower", false, &bound);
        p.lower = bound;
      }
      if (t.get("upper")) {
        WithNumber(t, "upper", prefix + "upper", false, &bound);
        p.upper = bound;
      }
      if (p.lower && p.upper && !(*p.lower < *p.upper)) {
        Add(p.line, prefix + "upper", FormatDouble(*p.upper), "an upper bound greater than lower = " + FormatDouble(*p.lower));
      }
      spec_.parameters.push_back(std::move(p));
    }
  }

  /// Initial values (from the problems where not given), bounds, and that every problem uses
  /// every parameter that applies to it.
  void CheckParameters() {
    const std::size_t n_flights = spec_.flights.size();
    for (FitParameter& p : spec_.parameters) {
      const std::string key = "parameter " + p.path;
      if (p.initial.size() > 1 && p.initial.size() != n_flights) {
        Add(p.line, key + ".initial", std::to_string(p.initial.size()) + " values",
            "one initial value per flight (" + std::to_string(n_flights) + ")");
        continue;
      }
      if (p.initial.empty()) {
        for (const FitFlight& f : spec_.flights) {
          const auto v = GetScalar(f.problem, p.paths.front());
          if (!v) {
            Add(p.line, key + ".initial", "", "an initial value (" + f.problem_file + " does not set " + p.paths.front() + ")");
            break;
          }
          p.initial.push_back(*v);
        }
        if (p.initial.size() != n_flights) continue;
        if (!p.per_flight && std::any_of(p.initial.begin(), p.initial.end(), [&](double v) { return v != p.initial[0]; })) {
          Add(p.line, key + ".initial", "", "an initial value: the flights' problems give different values of this shared parameter");
          continue;
        }
        if (!p.per_flight) p.initial.resize(1);
      }
      for (double v : p.initial) {
        if ((p.lower && v < *p.lower) || (p.upper && v > *p.upper)) {
          Add(p.line, key + ".initial", FormatDouble(v), "an initial value within the bounds [" +
                  (p.lower ? FormatDouble(*p.lower) : "-inf") + ", " + (p.upper ? FormatDouble(*p.upper) : "inf") + "]");
        }
      }
    }
    if (!issues_.empty()) return;
    for (std::size_t i = 0; i < n_flights; ++i) {
      const FitFlight& f = spec_.flights[i];
      ParameterSeeds<double> seeds;
      std::map<std::string, int> lines;
      for (const FitParameter& p : spec_.parameters) {
        for (const std::string& path : p.paths) {
          seeds[path] = p.initial[p.initial.size() == 1 ? 0 : i];
          lines[path] = p.line;
        }
      }
      try {
        (void)BuildScenario<double>(f.problem, seeds);
      } catch (const InputError& e) {
        for (const InputIssue& issue : e.issues()) {
          const auto it = lines.find(issue.key_path);
          if (it == lines.end()) {
            issues_.push_back(issue);
          } else {
            Add(it->second, "parameter " + issue.key_path, issue.value,
                "a path that flight " + f.name + "'s problem (" + f.problem_file + ") uses: " + issue.expected);
          }
        }
      }
    }
  }

  std::string source_;
  std::filesystem::path base_dir_;
  FitSpec spec_;
  std::map<std::string, double, std::less<>> global_sigma_;
  std::vector<InputIssue> issues_;
};

}  // namespace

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
  std::ifstream in(file, std::ios::binary);
  std::error_code error;
  if (!in || std::filesystem::is_directory(file, error)) {
    throw InputError(InputIssue{file.string(), "", 0, "",
                                std::filesystem::exists(file, error) ? "a readable fit file (TOML)"
                                                                     : "an existing fit file (TOML)"});
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return ParseFitFile(text, file.string(), file.parent_path());
}

FitSpec ParseFitFile(std::string_view toml_text, const std::string& source_name,
                     const std::filesystem::path& base_dir) {
  return FitReader(source_name, base_dir).Read(toml_text);
}

}  // namespace sixdof
