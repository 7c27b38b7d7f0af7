#include "sixdof/problem/validate_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sixdof/core/error.h"
#include "sixdof/input/read_context.h"
#include "sixdof/input/stored_values.h"
#include "sixdof/math/table.h"
#include "sixdof/problem/problem_schema.h"
#include "problem/validate_limits.h"

namespace sixdof {
namespace {

constexpr std::string_view kConstantWindRule =
    "exactly one of wind.speed_mps + wind.from_azimuth_deg or wind.north_mps + wind.east_mps "
    "for wind.model = \"constant\"";
constexpr std::string_view kWindTableRule =
    "exactly one of wind.speed_mps_table + wind.from_azimuth_deg_table or wind.north_mps_table "
    "+ wind.east_mps_table, one value per wind.altitude_m breakpoint, for wind.model = \"table\"";

std::string Quote(std::string_view text) { return QuoteTomlString(text); }

bool AllFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

/// Runs every check on one spec and collects the issues.
class Validator {
 public:
  explicit Validator(const ProblemSpec& spec) : spec_(spec) {}

  std::vector<InputIssue> Run() {
    CheckStoredValues();
    CheckEarth();
    CheckAtmosphere();
    CheckWind();
    CheckVehicle();
    CheckAero();
    CheckInitial();
    CheckDynamics();
    CheckIntegrator();
    CheckOutput();
    CheckTermination();
    internal::CheckLimits(spec_, [this](std::string_view path, std::string value, std::string expected) {
      Fail(path, std::move(value), std::move(expected));
    });
    return std::move(issues_);
  }

 private:
  // --- recording --------------------------------------------------------------------------

  /// Records an issue at `path`, located through source_lines: the key's line, else its
  /// section's line; a key set by --set is reported as "--set path" without a file.
  void Fail(std::string_view path, std::string value, std::string expected) {
    const auto& lines = spec_.source_lines;
    const auto key_line = lines.find(std::string(path));
    if (key_line != lines.end() && key_line->second == 0) {
      issues_.push_back(
          InputIssue{"", std::string(kSetIssuePrefix) + std::string(path), 0, std::move(value), std::move(expected)});
      return;
    }
    int line = 0;
    if (key_line != lines.end()) {
      line = key_line->second;
    } else if (const auto section = lines.find(std::string(path.substr(0, path.find('.'))));
               section != lines.end()) {
      line = section->second;
    }
    issues_.push_back(InputIssue{spec_.source_file, std::string(path), line, std::move(value),
                                 std::move(expected)});
  }

  /// Records an issue unless `ok`. Non-finite values are skipped: CheckFinite reports them.
  void Require(std::string_view path, double value, bool ok, std::string expected) {
    if (ok || !std::isfinite(value)) return;
    Fail(path, FormatDouble(value), std::move(expected));
  }

  static std::string Unit(std::string_view unit) {
    return unit.empty() ? "" : " (" + std::string(unit) + ")";
  }
  void Positive(std::string_view path, double value, std::string_view unit) {
    Require(path, value, value > 0.0, "> 0" + Unit(unit));
  }
  void NonNegative(std::string_view path, double value, std::string_view unit) {
    Require(path, value, value >= 0.0, ">= 0" + Unit(unit));
  }
  void RequireInteger(std::string_view path, long value, bool ok, std::string expected) {
    if (!ok) Fail(path, std::to_string(value), std::move(expected));
  }

  // --- registry-wide checks ---------------------------------------------------------------

  /// No NaN or infinity in any number, optional number or array; strings restricted to a set
  /// (also for specs built in code rather than loaded).
  void CheckStoredValues() {
    for (StoredValueProblem& p : sixdof::CheckStoredValues(ProblemSchema(), &spec_)) {
      Fail(p.path, std::move(p.value), std::move(p.expected));
    }
  }

  // --- sections ---------------------------------------------------------------------------

  void CheckEarth() {
    const EarthSpec& e = spec_.earth;
    Positive("earth.radius_m", e.radius_m, "m");
    Positive("earth.semi_major_axis_m", e.semi_major_axis_m, "m");
    Positive("earth.gm_m3ps2", e.gm_m3ps2, "m^3/s^2");
    Require("earth.flattening", e.flattening, e.flattening >= 0.0 && e.flattening < 1.0,
            "0 <= flattening < 1");
    if (e.surface_gravity_mps2) {
      Positive("earth.surface_gravity_mps2", *e.surface_gravity_mps2, "m/s^2");
    }
  }

  void CheckAtmosphere() {
    const AtmosphereSpec& a = spec_.atmosphere;
    NonNegative("atmosphere.density_kgpm3", a.density_kgpm3, "kg/m^3");
    Positive("atmosphere.speed_of_sound_mps", a.speed_of_sound_mps, "m/s");
    NonNegative("atmosphere.pressure_pa", a.pressure_pa, "Pa");
    Positive("atmosphere.temperature_k", a.temperature_k, "K");
  }

  void CheckWind() {
    if (spec_.wind.model == "constant") CheckConstantWind();
    if (spec_.wind.model == "table") CheckWindTable();
  }

  void CheckConstantWind() {
    const WindSpec& w = spec_.wind;
    const bool polar = w.speed_mps || w.from_azimuth_deg;
    const bool cartesian = w.north_mps || w.east_mps;
    if (!polar && !cartesian) {
      Fail("wind.model", Quote(w.model), std::string(kConstantWindRule));
    } else if (polar && cartesian) {
      const char* path = w.north_mps ? "wind.north_mps" : "wind.east_mps";
      Fail(path, FormatDouble(w.north_mps ? *w.north_mps : *w.east_mps),
           "no north/east component together with speed_mps/from_azimuth_deg: " +
               std::string(kConstantWindRule));
    } else if (polar) {
      RequirePartner("wind.speed_mps", w.speed_mps, "wind.from_azimuth_deg", w.from_azimuth_deg);
    } else {
      RequirePartner("wind.north_mps", w.north_mps, "wind.east_mps", w.east_mps);
    }
    if (w.speed_mps) NonNegative("wind.speed_mps", *w.speed_mps, "m/s");
  }

  /// Of a pair of optional keys, one given: reports the missing one.
  void RequirePartner(std::string_view path_a, const std::optional<double>& a,
                      std::string_view path_b, const std::optional<double>& b) {
    if (a.has_value() == b.has_value()) return;
    const std::string_view missing = a ? path_b : path_a;
    const std::string_view given = a ? path_a : path_b;
    Fail(missing, "",
         "a number together with " + std::string(given) + ": " + std::string(kConstantWindRule));
  }

  void CheckWindTable() {
    const WindSpec& w = spec_.wind;
    CheckBreakpoints(w.altitude_m);
    const bool polar = !w.speed_mps_table.empty() || !w.from_azimuth_deg_table.empty();
    const bool cartesian = !w.north_mps_table.empty() || !w.east_mps_table.empty();
    if (!polar && !cartesian) {
      Fail("wind.model", Quote(w.model), std::string(kWindTableRule));
      return;
    }
    if (polar && cartesian) {
      const bool north = !w.north_mps_table.empty();
      Fail(north ? "wind.north_mps_table" : "wind.east_mps_table",
           FormatDoubleList(north ? w.north_mps_table : w.east_mps_table),
           "no north/east table together with speed/from-azimuth tables: " +
               std::string(kWindTableRule));
      return;
    }
    if (polar) {
      RequireTableLength("wind.speed_mps_table", w.speed_mps_table);
      RequireTableLength("wind.from_azimuth_deg_table", w.from_azimuth_deg_table);
      if (AllFinite(w.speed_mps_table))
        CheckNonNegativeTable("wind.speed_mps_table", w.speed_mps_table);
    } else {
      RequireTableLength("wind.north_mps_table", w.north_mps_table);
      RequireTableLength("wind.east_mps_table", w.east_mps_table);
    }
  }

  /// At least two breakpoints, strictly increasing; names the first offending index.
  void CheckBreakpoints(const std::vector<double>& altitude) {
    if (altitude.size() < 2) {
      Fail("wind.altitude_m", FormatDoubleList(altitude),
           "at least 2 breakpoints for wind.model = \"table\"");
      return;
    }
    if (!AllFinite(altitude)) return;
    for (std::size_t i = 1; i < altitude.size(); ++i) {
      if (altitude[i] > altitude[i - 1]) continue;
      Fail("wind.altitude_m", FormatDoubleList(altitude),
           "strictly increasing breakpoints; element " + std::to_string(i) + " (" +
               FormatDouble(altitude[i]) + ") is not greater than element " +
               std::to_string(i - 1) + " (" + FormatDouble(altitude[i - 1]) + ")");
      return;
    }
  }

  void RequireTableLength(std::string_view path, const std::vector<double>& values) {
    const std::size_t n = spec_.wind.altitude_m.size();
    if (values.size() == n) return;
    Fail(path, FormatDoubleList(values),
         std::to_string(n) + " values, one per wind.altitude_m breakpoint (" +
             std::string(kWindTableRule) + ")");
  }

  void CheckNonNegativeTable(std::string_view path, const std::vector<double>& values) {
    const auto bad = std::find_if(values.begin(), values.end(), [](double v) { return v < 0; });
    if (bad == values.end()) return;
    Fail(path, FormatDoubleList(values),
         "values >= 0 (m/s); element " + std::to_string(bad - values.begin()) + " is " +
             FormatDouble(*bad));
  }

  void CheckVehicle() {
    const VehicleSpec& v = spec_.vehicle;
    Positive("vehicle.mass_kg", v.mass_kg, "kg");
    Positive("vehicle.inertia_x_kgm2", v.inertia_x_kgm2, "kg m^2");
    Positive("vehicle.inertia_y_kgm2", v.inertia_y_kgm2, "kg m^2");
    Positive("vehicle.inertia_z_kgm2", v.inertia_z_kgm2, "kg m^2");
    CheckTriangle("inertia_x_kgm2", v.inertia_x_kgm2, "inertia_y_kgm2", v.inertia_y_kgm2,
                  "inertia_z_kgm2", v.inertia_z_kgm2);
    CheckTriangle("inertia_y_kgm2", v.inertia_y_kgm2, "inertia_x_kgm2", v.inertia_x_kgm2,
                  "inertia_z_kgm2", v.inertia_z_kgm2);
    CheckTriangle("inertia_z_kgm2", v.inertia_z_kgm2, "inertia_x_kgm2", v.inertia_x_kgm2,
                  "inertia_y_kgm2", v.inertia_y_kgm2);
  }

  /// A principal moment of inertia is at most the sum of the other two (equality: a flat
  /// body; a relative slack of a few ulps admits values computed for one).
  void CheckTriangle(std::string_view name, double value, std::string_view name_b, double b,
                     std::string_view name_c, double c) {
    if (!(value > 0.0 && b > 0.0 && c > 0.0) || !std::isfinite(b + c)) return;
    const double slack = 1.0 + 4.0 * std::numeric_limits<double>::epsilon();
    Require("vehicle." + std::string(name), value, value <= (b + c) * slack,
            "<= " + std::string(name_b) + " + " + std::string(name_c) + " = " +
                FormatDouble(b + c) + " (triangle inequality of principal moments of inertia)");
  }

  void CheckAero() {
    const AeroSpec& a = spec_.aero;
    Positive("aero.reference_area_m2", a.reference_area_m2, "m^2");
    const KeyInfo* length = FindKey("aero.reference_length_m");
    const bool used = length != nullptr && length->IsRequired(&spec_);
    Require("aero.reference_length_m", a.reference_length_m,
            a.reference_length_m > 0.0 || (a.reference_length_m == 0.0 && !used),
            used ? "> 0 (m): a non-zero moment coefficient uses it (its axis has no reference "
                   "length of its own)"
                 : "> 0 (m), or 0 when no moment coefficient uses it");
    const std::pair<const char*, const std::optional<double>*> axes[] = {
        {"aero.roll_reference_length_m", &a.roll_reference_length_m},
        {"aero.pitch_reference_length_m", &a.pitch_reference_length_m},
        {"aero.yaw_reference_length_m", &a.yaw_reference_length_m}};
    for (const auto& [path, value] : axes) {
      if (*value) Positive(path, **value, "m");
    }
    Positive("aero.minimum_airspeed_mps", a.minimum_airspeed_mps, "m/s");
    if (a.model == "nol") {
      Positive("aero.reference_length_m", a.reference_length_m, "m: the report's d");
      const int sym = a.roll_symmetry_deg;
      RequireInteger("aero.roll_symmetry_deg", sym, sym == 90 || sym == 180 || sym == 360,
                     "90, 180 or 360");
    } else if (!a.tables.empty()) {
      Fail("aero." + a.tables.begin()->first, "[aero." + a.tables.begin()->first + "]",
           "no coefficient tables with aero.model = \"" + a.model +
               "\" (set aero.model = \"nol\" to use them)");
    }
    if (a.force_free_above_m) {
      Require("aero.force_free_above_m", *a.force_free_above_m, std::isfinite(*a.force_free_above_m),
              "a finite altitude (m)");
    }
    for (const auto& [name, table] : a.tables) CheckTable("aero." + name, table);
    if (spec_.atmosphere.density_deviation) {
      CheckTable("atmosphere.density_deviation", *spec_.atmosphere.density_deviation);
    }
  }

  /// A table built in code (not read from a file) gets the loader's checks here.
  void CheckTable(const std::string& path, const TableSpec& table) {
    if (table.constant) {
      if (!std::isfinite(*table.constant)) Fail(path + ".constant", FormatDouble(*table.constant), "a finite number");
    } else {
      try {
        Table(path, table.axes, table.values, Interpolation::kLinear);
      } catch (const InputError& error) {
        for (const InputIssue& issue : error.issues()) Fail(issue.key_path, issue.value, issue.expected);
      }
    }
    if (!std::isfinite(table.scale)) Fail(path + ".scale", FormatDouble(table.scale), "a finite number");
  }

  void CheckInitial() {
    const InitialSpec& i = spec_.initial;
    Require("initial.latitude_deg", i.latitude_deg, std::abs(i.latitude_deg) <= 90.0,
            "a latitude in [-90, 90] (deg)");
    Require("initial.altitude_m", i.altitude_m, i.altitude_m > -5000.0, "> -5000 (m)");
  }

  void CheckDynamics() {
    const DynamicsSpec& d = spec_.dynamics;
    const VehicleSpec& v = spec_.vehicle;
    if (d.body_axes == "nonrolling" && v.inertia_y_kgm2 != v.inertia_z_kgm2) {
      Fail("dynamics.body_axes", Quote(d.body_axes),
           "\"rolling\": vehicle.inertia_y_kgm2 = " + FormatDouble(v.inertia_y_kgm2) +
               " != vehicle.inertia_z_kgm2 = " + FormatDouble(v.inertia_z_kgm2) +
               ", and if I_y != I_z the rolling frame must be used");
    }
    RequireInteger("dynamics.orthogonality_iterations", d.orthogonality_iterations,
                   d.orthogonality_iterations >= 0, ">= 0");
  }

  void CheckIntegrator() {
    const IntegratorSpec& g = spec_.integrator;
    Positive("integrator.relative_tolerance", g.relative_tolerance, "");
    Positive("integrator.absolute_tolerance", g.absolute_tolerance, "");
    NonNegative("integrator.initial_step_s", g.initial_step_s, "s");
    NonNegative("integrator.max_step_s", g.max_step_s, "s");
    NonNegative("integrator.min_step_s", g.min_step_s, "s");
    if (g.max_step_s > 0.0 && std::isfinite(g.max_step_s)) {
      Require("integrator.min_step_s", g.min_step_s, g.min_step_s < g.max_step_s,
              "< integrator.max_step_s = " + FormatDouble(g.max_step_s) + " (s)");
    }
    if (g.method == "rk4") {
      Require("integrator.step_s", g.step_s, g.step_s > 0.0,
              "> 0 (s) for integrator.method = \"rk4\"");
    }
    RequireInteger("integrator.max_steps", g.max_steps, g.max_steps > 0, "> 0");
    if (g.method == "fnol3") CheckFnol3();
  }

  void CheckFnol3() {
    const IntegratorSpec& g = spec_.integrator;
    Require("integrator.step_s", g.step_s, g.step_s > 0.0,
            "> 0 (s) for integrator.method = \"fnol3\" (the initial step G)");
    RequireInteger("integrator.fnol3_mode", g.fnol3_mode,
                   g.fnol3_mode >= 1 && g.fnol3_mode <= 3,
                   "1 (Runge-Kutta), 2 (Runge-Kutta start, then Adams-Moulton) or 3 (Runge-Kutta "
                   "with error estimates, constant step)");
    // FNOL-3 decides on NE = ENE truncated: 0 < ENE < 1 would silently mean a constant step.
    Require("integrator.fnol3_ene", g.fnol3_ene, g.fnol3_ene == 0.0 || g.fnol3_ene >= 1.0,
            "0 (constant step) or >= 1 (error band [10^(-ENE-3), 10^(-ENE)])");
    Positive("integrator.fnol3_length_unit_m", g.fnol3_length_unit_m, "m");
    if (g.fnol3_error == "mixed") {
      Require("integrator.fnol3_mixed_below", g.fnol3_mixed_below, g.fnol3_mixed_below > 0.0,
              "> 0 for integrator.fnol3_error = \"mixed\" (the listing's ERROR > 0)");
    }
  }

  void CheckOutput() {
    const OutputSpec& o = spec_.output;
    NonNegative("output.every_s", o.every_s, "s");
    RequireInteger("output.every_steps", o.every_steps, o.every_steps >= 0, ">= 0");
    if (o.every_s == 0.0 && o.every_steps == 0) {
      Fail("output.every_s", FormatDouble(o.every_s),
           "> 0 (s), or output.every_steps > 0: one of them must select the samples");
    }
  }

  void CheckTermination() {
    const double t0 = spec_.initial.time_s;
    const double tf = spec_.termination.time_s;
    if (!std::isfinite(t0)) return;
    Require("termination.time_s", tf, tf > t0, "> initial.time_s = " + FormatDouble(t0) + " (s)");
  }

  const ProblemSpec& spec_;
  std::vector<InputIssue> issues_;
};

}  // namespace

void ValidateProblem(const ProblemSpec& spec) { ValidateProblemTree(spec, ""); }

void ValidateProblemTree(const ProblemSpec& spec, const std::string& key_prefix) {
  std::vector<InputIssue> issues = Validator(spec).Run();
  internal::AppendUpperStageIssues(spec, &issues);
  for (InputIssue& issue : issues) {
    if (issue.file == spec.source_file && !issue.key_path.empty()) {
      issue.key_path = key_prefix + issue.key_path;
    }
  }
  if (!issues.empty()) throw InputError(std::move(issues));
}

}  // namespace sixdof
