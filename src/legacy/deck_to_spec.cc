// KY(1)-KY(35) and Y(200)-Y(238) of NOLTR 64-225 (Tables 8, 9; MAIN, SETUP, DERIV, TERM,
// AERO) -> ProblemSpec. English units are converted here:
//   ft -> m (0.3048, exact), slug -> kg, slug ft^2 -> kg m^2, deg kept in *_deg keys.
// Constants of the listing and how they are represented:
//   - gravity: DERIV's 32.174 R_E^2 / r^3 (ft/s^2) -> earth.surface_gravity_mps2 =
//     32.174 ft/s^2 = 9.8066352 m/s^2 on the sphere of radius Y(229), inverse square;
//   - atmosphere: ARDCFT (reference 4) -> atmosphere.model = "ardc1959". DERIV forms
//     Qbar = .00118845 rho/rho_0 V_A^2 (slug/ft^3: rho_0 = 0.0023769 slug/ft^3 = 1.22500
//     kg/m^3) and M = V_A / (1116.4 c/c_0) (1116.4 ft/s = 340.279 m/s): the same sea-level
//     values as the ARDC model rounded to 5 digits (ardc1959.h: 1.225014 kg/m^3, 340.292 m/s,
//     i.e. 1.1e-5 and 3.8e-5 relative); sixdof uses the model's own values;
//   - density deviation: rho = rho_A (1 + D(h)), table KY(33) -> atmosphere.density_deviation;
//   - winds: V_W(h), A_W(h) (KY(34), KY(35)), each linearly interpolated on its own altitude
//     breakpoints (FROMRA) -> wind.model = "table" with speed and from-azimuth per breakpoint on
//     the union of both tables' breakpoints, where each is evaluated by its own table: the
//     union reproduces both piecewise-linear functions exactly, also when extrapolated.
// The listing's frames differ from the problem file's only by the fixed permutation of the
// inertial axes (its X_R polar); the report's initial set (eq 28) is initial.type = "report".

#include "legacy/deck_to_spec.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <utility>

#include "sixdof/core/units.h"
#include "sixdof/math/linear_table_1d.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/problem/table_paths.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/vehicle/nol_aero.h"
#include "legacy/deck_cards.h"

namespace sixdof::deck {
namespace {

constexpr double kFt = units::kFootToMeter;
constexpr double kListingG0FtPerS2 = 32.174;  // DERIV: Y(107) = 32.174 R_E^2 / r^3


class RunConverter {
 public:
  RunConverter(const LegacyDeck& deck, const DeckRun& run, std::vector<InputIssue>* issues)
      : deck_(deck), run_(run), issues_(issues) {}

  ProblemSpec Convert() {
    ProblemSpec& s = spec_;
    s.source_file = deck_.source;
    const std::string stem = std::filesystem::path(deck_.source).stem().string();
    s.problem.name = stem + "_run" + std::to_string(run_.index);
    s.problem.description = "NOLTR 64-225 card deck " + deck_.source + ", run " +
                            std::to_string(run_.index) + " (INT card " +
                            std::to_string(run_.int_card) + "): KY(2) run number " +
                            std::to_string(KY(2)) + ", KY(1) date " + std::to_string(KY(1));
    CheckControls();
    Earth();
    Atmosphere();
    Wind();
    Vehicle();
    Aero();
    Initial();
    Dynamics();
    Integrator();
    Output();
    Termination();
    if (issues_->size() == issues_before_) {
      try {
        ValidateProblem(spec_);
      } catch (const InputError& e) {
        for (const InputIssue& issue : e.issues()) issues_->push_back(issue);
      }
    }
    return std::move(spec_);
  }

 private:
  double Y(int i) const { return run_.y[static_cast<std::size_t>(i)]; }
  long KY(int i) const { return run_.ky[static_cast<std::size_t>(i)]; }

  void Bad(const DeckField& f, const std::string& what, const std::string& expected) {
    issues_->push_back(InputIssue{deck_.source, FieldName(f, what), f.card, "'" + f.text + "'",
                                  expected + " (run " + std::to_string(run_.index) + ")"});
  }
  void BadY(int i, const std::string& expected) {
    Bad(run_.y_field[static_cast<std::size_t>(i)], "Y(" + std::to_string(i) + ") " + YName(i),
        expected);
  }
  void BadKy(int i, const std::string& expected) {
    Bad(run_.ky_field[static_cast<std::size_t>(i)], "KY(" + std::to_string(i) + ") " + KyName(i),
        expected);
  }
  /// Records the card of a key (ValidateProblem's messages then name it).
  void FromY(const std::string& path, int i) {
    spec_.source_lines[path] = run_.y_field[static_cast<std::size_t>(i)].card;
    spec_.source_lines[path.substr(0, path.find('.'))] = run_.int_card;
  }
  void FromKy(const std::string& path, int i) {
    spec_.source_lines[path] = run_.ky_field[static_cast<std::size_t>(i)].card;
    spec_.source_lines[path.substr(0, path.find('.'))] = run_.int_card;
  }
  void PositiveY(int i) {
    if (!(Y(i) > 0.0)) BadY(i, "> 0");
  }

  /// KY(3)-KY(12) (Table 8; Appendix A item 6; "Options and Controls").
  void CheckControls() {
    if (KY(3) < 1 || KY(3) > 3) {
      BadKy(3, "J = 1 (Runge-Kutta), 2 (Runge-Kutta start, then Adams-Moulton: automatic step "
               "adjustment) or 3 (Runge-Kutta with error estimates, constant step)");
    }
    if (KY(4) != 19) BadKy(4, "N = 19, the number of differential equations of this program");
    if (KY(5) != 0) BadKy(5, "L = 0 (\"always equal to zero in this program\")");
    if (KY(6) != 1) BadKy(6, "M = 1 (\"always equal to 1 in this program\")");
    if (KY(7) != 0 && KY(7) != 1) BadKy(7, "0 (no winds) or 1 (winds, tables KY(34), KY(35))");
    if (KY(7) == 1 && deck_.jo < 35) {
      BadKy(7, "0: winds need the tables KY(34) and KY(35), i.e. JO >= 35 (JO = " +
                   std::to_string(deck_.jo) + ")");
    }
    if (KY(8) != 0 && KY(8) != 1) BadKy(8, "0 (no correction) or 1 (TERM corrects [l_B] 3 times "
                                           "each time step)");
    if (KY(9) < 1) BadKy(9, ">= 1: a line is printed every KY(9) integration steps");
    if (KY(10) < 0) BadKy(10, ">= 0: [l_B][l_B]^T every KY(10) steps (0: not printed)");
    if (KY(11) < 1 || KY(11) > 3) BadKy(11, "1 (90 deg), 2 (180 deg) or 3 (360 deg roll symmetry)");
    if (KY(12) != 0 && KY(12) != 1) BadKy(12, "0 (nonrolling) or 1 (rolling body axes)");
    if (KY(12) == 0 && Y(231) != Y(232)) {
      BadKy(12, "1 (rolling axes): I_y = Y(231) differs from I_z = Y(232), and if I_y != I_z the "
                "rolling frame must be used");
    }
  }

  void Earth() {
    EarthSpec& e = spec_.earth;
    e.model = "sphere";
    e.gravity = "inverse_square";
    PositiveY(229);
    e.radius_m = Y(229) * kFt;
    FromY("earth.radius_m", 229);
    e.surface_gravity_mps2 = kListingG0FtPerS2 * kFt;
    e.rotation = Y(204) != 0.0;  // option e: Y(204) = 0, non-rotating
    e.rotation_rate_radps = Y(204);
    FromY("earth.rotation_rate_radps", 204);
  }

  /// The table selected by KY(i) for a quantity of `max_dimension` arguments, or nullptr.
  const DeckTable* Select(int i, int max_dimension, bool exact, const std::string& arguments) {
    const long number = KY(i);
    const int count = static_cast<int>(deck_.tables.size());
    if (number < 1 || number > count) {
      BadKy(i, "a table number from 1 to " + std::to_string(count) + " (the deck" +
                   (deck_.itab == 0 ? "" : "'s tape") + " carries " + std::to_string(count) +
                   " tables)");
      return nullptr;
    }
    const DeckTable& t = deck_.tables[static_cast<std::size_t>(number - 1)];
    const int dim = t.table.dimension();
    if (dim > max_dimension || (exact && dim != max_dimension)) {
      BadKy(i, "a table of " + arguments + "; table " + std::to_string(number) + " (card " +
                   std::to_string(t.card) + " of " + t.source + ") is a function of " +
                   std::to_string(dim) + " variable" + (dim == 1 ? "" : "s"));
      return nullptr;
    }
    return &t;
  }

  TableSpec ToTableSpec(const DeckTable& t, const std::string& section, double axis_scale) {
    TableSpec spec;
    spec.source = t.source + " table " + std::to_string(t.number) + " (card " +
                  std::to_string(t.card) + ")";
    spec.line = t.card;
    const std::vector<std::string> names = TableAxisNames(section);
    for (int a = 0; a < t.table.dimension(); ++a) {
      spec.axis_names.push_back(names[static_cast<std::size_t>(a)]);
      std::vector<double> axis = t.table.axes()[static_cast<std::size_t>(a)];
      for (double& x : axis) x *= axis_scale;
      spec.axes.push_back(std::move(axis));
    }
    spec.values = t.table.values();
    return spec;
  }

  void Atmosphere() {
    spec_.atmosphere.model = "ardc1959";
    if (const DeckTable* d = Select(33, 1, true, "D(h), h in ft")) {
      spec_.atmosphere.density_deviation =
          ToTableSpec(*d, "atmosphere.density_deviation", kFt);
      FromKy("atmosphere.density_deviation", 33);
    }
  }

  void Wind() {
    if (KY(7) != 1) return;  // DERIV label 9: no wind (Y(227), Y(228) unused: MAIN label 27)
    const DeckTable* speed = Select(34, 1, true, "V_W(h) (ft/s, h in ft)");
    const DeckTable* azimuth = Select(35, 1, true, "A_W(h) (deg, h in ft)");
    if (speed == nullptr || azimuth == nullptr) return;
    WindSpec& w = spec_.wind;
    w.model = "table";
    const std::vector<double>& hs = speed->table.axes()[0];
    const std::vector<double>& ha = azimuth->table.axes()[0];
    std::set<double> all(hs.begin(), hs.end());
    all.insert(ha.begin(), ha.end());
    const LinearTable1D vs(hs, speed->table.values()), va(ha, azimuth->table.values());
    const auto value_at = [](const std::vector<double>& x, const std::vector<double>& y,
                             const LinearTable1D& f, double h) {
      const auto it = std::find(x.begin(), x.end(), h);  // own breakpoints: exact
      return it != x.end() ? y[static_cast<std::size_t>(it - x.begin())] : f.Evaluate(h);
    };
    for (double h : all) {
      w.altitude_m.push_back(h * kFt);
      w.speed_mps_table.push_back(value_at(hs, speed->table.values(), vs, h) * kFt);
      w.from_azimuth_deg_table.push_back(value_at(ha, azimuth->table.values(), va, h));
    }
    FromKy("wind.altitude_m", 34);
    FromKy("wind.speed_mps_table", 34);
    FromKy("wind.from_azimuth_deg_table", 35);
    // MAIN (label 28) takes the launch wind from Y(227), Y(228) for the initial attitude; DERIV
    // takes the tables. sixdof uses the tables for both, so they must agree.
    const double h0 = Y(215);
    const double v_table = vs.Evaluate(h0), a_table = va.Evaluate(h0);
    if (std::abs(Y(227) - v_table) > 1e-6 * std::max(1.0, std::abs(v_table))) {
      BadY(227, "the wind table KY(34) at the launch altitude Y(215) = " + run_.y_field[215].text +
                    " ft, " + FormatDouble(v_table) + " ft/s (sixdof takes the launch wind from "
                    "the tables, as DERIV does afterwards)");
    }
    const double turn = std::remainder(Y(228) - a_table, 360.0);
    if (v_table != 0.0 && std::abs(turn) > 1e-6 * std::max(1.0, std::abs(a_table))) {
      BadY(228, "the wind table KY(35) at the launch altitude Y(215), " + FormatDouble(a_table) +
                    " deg (sixdof takes the launch wind from the tables, as DERIV does "
                    "afterwards)");
    }
  }

  void Vehicle() {
    VehicleSpec& v = spec_.vehicle;
    for (int i : {230, 231, 232, 233}) PositiveY(i);
    v.inertia_x_kgm2 = Y(230) * units::kSlugFt2ToKgM2;
    v.inertia_y_kgm2 = Y(231) * units::kSlugFt2ToKgM2;
    v.inertia_z_kgm2 = Y(232) * units::kSlugFt2ToKgM2;
    v.mass_kg = Y(233) * units::kSlugToKilogram;
    FromY("vehicle.inertia_x_kgm2", 230);
    FromY("vehicle.inertia_y_kgm2", 231);
    FromY("vehicle.inertia_z_kgm2", 232);
    FromY("vehicle.mass_kg", 233);
  }

  void Aero() {
    AeroSpec& a = spec_.aero;
    a.model = "nol";
    PositiveY(234);
    PositiveY(235);
    a.reference_area_m2 = Y(234) * kFt * kFt;
    a.reference_length_m = Y(235) * kFt;
    FromY("aero.reference_area_m2", 234);
    FromY("aero.reference_length_m", 235);
    // delta in rad (C_ldelta per rad); delta_A, delta_B "rad or deg depending on C_mdeltaA":
    // taken as rad, so the product C_mdeltaA delta_A of eq 6 is the deck's either way.
    a.fin_cant_deg = Y(236) * units::kRadToDeg;
    a.asymmetry_a_deg = Y(237) * units::kRadToDeg;
    a.asymmetry_b_deg = Y(238) * units::kRadToDeg;
    FromY("aero.fin_cant_deg", 236);
    FromY("aero.asymmetry_a_deg", 237);
    FromY("aero.asymmetry_b_deg", 238);
    a.roll_symmetry_deg = KY(11) == 1 ? 90 : KY(11) == 2 ? 180 : 360;  // AERO labels 20-25
    FromKy("aero.roll_symmetry_deg", 11);
    a.force_free_above_m = Y(203) * kFt;  // DERIV: IF(Y(215)-Y(203)) 15,15,20
    FromY("aero.force_free_above_m", 203);
    a.damping_rates = "inertial";  // eq 6 uses the body rates p, q, r
    for (int c = 0; c < kNumNolCoefficients; ++c) {
      const bool roll = NolCoefficientIsRollDependent(c);
      const std::string section = std::string("aero.") + NolCoefficientName(c);
      const DeckTable* t =
          Select(21 + c, roll ? 3 : 2, false,
                 std::string(CoefficientSymbol(c)) +
                     (roll ? " (M, alpha_bar, theta'): at most 3 variables"
                           : " (M, alpha_bar): at most 2 variables"));
      if (t == nullptr) continue;
      a.tables[NolCoefficientName(c)] = ToTableSpec(*t, section, 1.0);
      FromKy(section, 21 + c);
    }
  }

  void Initial() {
    InitialSpec& in = spec_.initial;
    in.type = "report";
    in.time_s = Y(208);
    in.altitude_m = Y(215) * kFt;
    in.speed_earth_mps = Y(216) * kFt;
    in.azimuth_deg = Y(217);
    in.flight_path_angle_deg = Y(218);
    in.aoa_plane_deg = Y(219);
    in.longitude_deg = Y(220);
    in.latitude_deg = Y(221);
    in.total_aoa_deg = Y(222);
    in.aero_roll_deg = Y(223);
    in.p_radps = Y(224);
    in.q_radps = Y(225);
    in.r_radps = Y(226);
    const std::pair<const char*, int> keys[] = {
        {"initial.time_s", 208},        {"initial.altitude_m", 215},
        {"initial.speed_earth_mps", 216}, {"initial.azimuth_deg", 217},
        {"initial.flight_path_angle_deg", 218}, {"initial.aoa_plane_deg", 219},
        {"initial.longitude_deg", 220}, {"initial.latitude_deg", 221},
        {"initial.total_aoa_deg", 222}, {"initial.aero_roll_deg", 223},
        {"initial.p_radps", 224},       {"initial.q_radps", 225},
        {"initial.r_radps", 226}};
    for (const auto& [path, i] : keys) FromY(path, i);
    if (Y(222) < 0.0 || Y(222) > 180.0) BadY(222, "a total angle of attack from 0 to 180 deg");
  }

  void Dynamics() {
    DynamicsSpec& d = spec_.dynamics;
    d.body_axes = KY(12) == 0 ? "nonrolling" : "rolling";
    FromKy("dynamics.body_axes", 12);
    d.orthogonality_correction = KY(8) == 1;  // TERM: IF(KY(8)) 5,5,1
    d.orthogonality_iterations = 3;           // TERM: DO 3 I = 1, 3
    FromKy("dynamics.orthogonality_correction", 8);
  }

  void Integrator() {
    IntegratorSpec& g = spec_.integrator;
    g.method = "fnol3";
    g.fnol3_mode = static_cast<int>(KY(3));
    FromKy("integrator.fnol3_mode", 3);
    if (!(Y(206) >= 0.0) || (Y(206) > 0.0 && Y(206) < 1.0)) {
      BadY(206, "ENE = 0 (constant step) or >= 1 (band [10^(-ENE-3), 10^(-ENE)]); FNOL-3 tests "
                "NE = ENE truncated, so 0 < ENE < 1 would silently mean a constant step");
    }
    g.fnol3_ene = Y(206);
    FromY("integrator.fnol3_ene", 206);
    // ERROR = Y(205): -1 absolute, 0 relative (Appendix A item 6g); FNOL-3 (label 886) also
    // takes EC > 0 as "absolute where |y| <= EC".
    g.fnol3_error = Y(205) < 0.0 ? "absolute" : Y(205) == 0.0 ? "relative" : "mixed";
    if (Y(205) > 0.0) g.fnol3_mixed_below = Y(205);
    FromY("integrator.fnol3_error", 205);
    g.fnol3_length_unit_m = kFt;  // the listing's errors of X_R, ... are in ft and ft/s
    if (!(Y(207) > 0.0)) BadY(207, "the initial interval of integration G > 0 (s)");
    g.step_s = Y(207);
    FromY("integrator.step_s", 207);
  }

  void Output() {
    spec_.output.every_s = 0.0;
    spec_.output.every_steps = static_cast<int>(std::max(1L, KY(9)));
    FromKy("output.every_steps", 9);
  }

  void Termination() {
    TerminationSpec& t = spec_.termination;
    t.altitude_m = Y(200) * kFt;  // TERM label 12: F = h - h_t while gamma_E <= 0
    FromY("termination.altitude_m", 200);
    // TERM label 13: Y(201) <= 0 means no time limit.
    t.time_s = Y(201) > 0.0 ? Y(201) : Y(208) + 1.0e6;
    FromY("termination.time_s", 201);
    if (Y(201) > 0.0 && Y(201) <= Y(208)) BadY(201, "t_t > t_0 = Y(208), or <= 0 (no time limit)");
    // TERM label 16: stops as soon as alpha_bar > alpha_bar_t; 180 deg or more never does.
    if (Y(202) < 180.0) {
      t.total_aoa_deg = Y(202);
      FromY("termination.total_aoa_deg", 202);
      if (!(Y(202) > Y(222))) {
        BadY(202, "alpha_bar_t greater than the initial alpha_bar Y(222) = " +
                      run_.y_field[222].text + " deg (TERM would end the run at its first step), "
                      "or >= 180 (no alpha_bar termination)");
      }
    }
  }

  const LegacyDeck& deck_;
  const DeckRun& run_;
  std::vector<InputIssue>* issues_;
  std::size_t issues_before_ = issues_->size();
  ProblemSpec spec_;
};

}  // namespace

ProblemSpec DeckRunToSpec(const LegacyDeck& deck, const DeckRun& run,
                          std::vector<InputIssue>* issues) {
  return RunConverter(deck, run, issues).Convert();
}

}  // namespace sixdof::deck
