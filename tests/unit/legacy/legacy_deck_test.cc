// The legacy card deck (legacy/legacy_deck.h): the hand-written decks of problems/legacy/,
// the KY/Y meanings and units, table selection by number, deck vs TOML equivalence, and bad
// cards reported with card number, columns and expectation.

#include "sixdof/legacy/legacy_deck.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sixdof/core/error.h"
#include "sixdof/core/units.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/simulation/simulate.h"
#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof {
namespace {

std::filesystem::path Legacy(const char* name) {
  return testing::SourceDir() / "problems" / "legacy" / name;
}

std::vector<std::string> Cards(const std::string& text) {
  std::vector<std::string> cards;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    cards.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return cards;
}

std::string Join(const std::vector<std::string>& cards) {
  std::string text;
  for (const std::string& c : cards) text += c + "\n";
  return text;
}

/// The number of the first card that starts with `prefix` (1-based).
int FindCard(const std::vector<std::string>& cards, const std::string& prefix, int from = 1) {
  for (int n = from; n <= static_cast<int>(cards.size()); ++n) {
    if (cards[static_cast<std::size_t>(n - 1)].rfind(prefix, 0) == 0) return n;
  }
  ADD_FAILURE() << "no card starting with '" << prefix << "'";
  return 0;
}

/// Parses text expected to be rejected; returns the message.
std::string Rejection(const std::string& text, const std::string& name = "deck.dat") {
  try {
    ParseLegacyDeck(text, name);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "deck accepted";
  return "";
}

TEST(LegacyDeckTest, TapeModeDeckWithTwoRunsSelectingDifferentCxTables) {
  const LegacyDeck deck = LoadLegacyDeck(Legacy("finner_rolls.dat"));
  EXPECT_EQ(deck.itab, 1);
  EXPECT_EQ(deck.jo, 35);
  ASSERT_EQ(deck.tables.size(), 16u);
  ASSERT_EQ(deck.runs.size(), 2u);
  const ProblemSpec& a = deck.runs[0].spec;
  const ProblemSpec& b = deck.runs[1].spec;
  EXPECT_EQ(deck.runs[0].ky[21], 1);
  EXPECT_EQ(deck.runs[1].ky[21], 2);
  // C_x of run 2 is table 2 = 1.2 x table 1; everything else is shared.
  ASSERT_EQ(a.aero.tables.at("cx").values.size(), b.aero.tables.at("cx").values.size());
  for (std::size_t k = 0; k < a.aero.tables.at("cx").values.size(); ++k) {
    EXPECT_NEAR(b.aero.tables.at("cx").values[k], 1.2 * a.aero.tables.at("cx").values[k], 1e-12);
  }
  EXPECT_EQ(a.aero.tables.at("cl").values, b.aero.tables.at("cl").values);
  EXPECT_EQ(a.aero.tables.at("cl").axes.size(), 3u);  // roll-dependent: M, alpha_bar, theta'
  EXPECT_EQ(a.aero.roll_symmetry_deg, 90);
  // Units converted at the boundary.
  EXPECT_DOUBLE_EQ(a.vehicle.mass_kg, 3.0 * units::kSlugToKilogram);
  EXPECT_DOUBLE_EQ(a.vehicle.inertia_y_kgm2, 6.5 * units::kSlugFt2ToKgM2);
  EXPECT_DOUBLE_EQ(a.initial.altitude_m, 500.0 * 0.3048);
  EXPECT_DOUBLE_EQ(a.initial.speed_earth_mps, 2400.0 * 0.3048);
  EXPECT_DOUBLE_EQ(a.earth.radius_m, 2.090223e7 * 0.3048);
  EXPECT_DOUBLE_EQ(*a.earth.surface_gravity_mps2, 32.174 * 0.3048);
  EXPECT_DOUBLE_EQ(*a.aero.force_free_above_m, 300000.0 * 0.3048);
  EXPECT_EQ(a.atmosphere.model, "ardc1959");
  EXPECT_EQ(a.atmosphere.density_deviation->axes[0], (std::vector<double>{0.0, 3048.0, 9144.0}));
  // Winds: V_W and A_W on the union of their breakpoints, each its own interpolant.
  EXPECT_EQ(a.wind.model, "table");
  EXPECT_EQ(a.wind.altitude_m.size(), 5u);
  EXPECT_DOUBLE_EQ(a.wind.speed_mps_table[2], 41.25 * 0.3048);      // V_W(5000 ft)
  EXPECT_DOUBLE_EQ(a.wind.from_azimuth_deg_table[1], 278.0);         // A_W(2000 ft)
  EXPECT_EQ(a.integrator.method, "fnol3");
  EXPECT_EQ(a.integrator.fnol3_mode, 2);
  EXPECT_EQ(a.integrator.fnol3_error, "absolute");
  EXPECT_DOUBLE_EQ(a.integrator.fnol3_length_unit_m, 0.3048);
  EXPECT_EQ(a.output.every_steps, 10);
  EXPECT_EQ(*a.termination.altitude_m, 0.0);
  EXPECT_EQ(a.termination.time_s, 2.0);
  EXPECT_EQ(*a.termination.total_aoa_deg, 30.0);
}

TEST(LegacyDeckTest, MemtabModeDeck) {
  const LegacyDeck deck = LoadLegacyDeck(Legacy("finner_memtab.dat"));
  EXPECT_EQ(deck.itab, 0);
  EXPECT_EQ(deck.jo, 33);
  EXPECT_EQ(deck.tables.size(), 13u);
  ASSERT_EQ(deck.runs.size(), 1u);
  const ProblemSpec& s = deck.runs[0].spec;
  EXPECT_EQ(deck.runs[0].ky[33], 13);  // from the KY(21)-KY(JO) cards
  EXPECT_EQ(s.wind.model, "none");
  EXPECT_EQ(s.dynamics.body_axes, "nonrolling");
  EXPECT_EQ(s.integrator.fnol3_mode, 1);
  EXPECT_EQ(s.integrator.fnol3_error, "relative");
}

// The hand-written TOML and the deck's run 1 fly the same trajectory with the same FNOL-3
// settings. Required 1e-9 relative; the two specs are built from the same doubles, so the
// difference is expected to be exactly zero (measured: 0).
TEST(LegacyDeckTest, DeckAndTomlGiveTheSameTrajectory) {
  const LegacyDeck deck = LoadLegacyDeck(Legacy("finner_rolls.dat"));
  ProblemSpec toml = LoadProblem(Legacy("finner_rolls_run1.toml"));
  ValidateProblem(toml);
  const SimulationResult<double> a = Simulate(BuildScenario<double>(deck.runs[0].spec));
  const SimulationResult<double> b = Simulate(BuildScenario<double>(toml));
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_TRUE(b.ok()) << b.message;
  ASSERT_EQ(a.samples.size(), b.samples.size());
  EXPECT_GT(a.samples.size(), 100u);
  double worst = 0.0;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    EXPECT_EQ(a.samples[k].time_s, b.samples[k].time_s);
    for (int i = 0; i < kStateSize; ++i) {
      const double x = a.samples[k].state(i), y = b.samples[k].state(i);
      worst = std::max(worst, std::abs(x - y) / std::max(1.0, std::abs(y)));
    }
  }
  std::printf("deck vs TOML: %zu samples, largest relative difference %.3g\n", a.samples.size(),
              worst);
  EXPECT_LE(worst, 1e-9);
  // The second run differs (its C_x table is 1.2 times the first's): more drag, slower.
  const SimulationResult<double> c = Simulate(BuildScenario<double>(deck.runs[1].spec));
  ASSERT_TRUE(c.ok());
  EXPECT_LT(VelocityI(c.final_sample().state).norm(), VelocityI(a.final_sample().state).norm());
}

TEST(LegacyDeckTest, TheTapeMayComeAsAFileOfItsOwn) {
  const std::string text = testing::ReadFile(Legacy("finner_rolls.dat"));
  std::vector<std::string> cards = Cards(text);
  const int end_of_taper = FindCard(cards, "~");
  const std::vector<std::string> tape(cards.begin(), cards.begin() + end_of_taper);
  const std::vector<std::string> job(cards.begin() + end_of_taper, cards.end());
  const LegacyDeck split = ParseLegacyDeck(Join(job), "job.dat", Join(tape), "tape.dat");
  const LegacyDeck whole = ParseLegacyDeck(text, "job.dat");
  ASSERT_EQ(split.runs.size(), 2u);
  EXPECT_EQ(split.tables.size(), 16u);
  EXPECT_EQ(split.runs[1].spec.aero.tables.at("cx").values,
            whole.runs[1].spec.aero.tables.at("cx").values);
  EXPECT_EQ(split.tables[0].source, "tape.dat");
  // Without its tape the same job is an error naming ITAB.
  const std::string message = Rejection(Join(job), "job.dat");
  EXPECT_NE(message.find("ITAB"), std::string::npos) << message;
  EXPECT_NE(message.find("--tape"), std::string::npos) << message;
}

// --- bad input: card number, columns, text and expectation ---------------------------------

class BadDeckTest : public ::testing::Test {
 protected:
  void SetUp() override { cards_ = Cards(testing::ReadFile(Legacy("finner_memtab.dat"))); }
  /// The message for the deck with card n replaced.
  std::string WithCard(int n, const std::string& card) {
    std::vector<std::string> c = cards_;
    c[static_cast<std::size_t>(n - 1)] = card;
    return Rejection(Join(c));
  }
  int YCard(int first_index) const {  // the 5E14.6 card holding Y(first_index)
    return FindCard(cards_, "    238") + 3 + (first_index - 200) / 5;
  }
  std::vector<std::string> cards_;
};

TEST_F(BadDeckTest, ACardLongerThan80Columns) {
  const int n = YCard(200);
  const std::string message = WithCard(n, cards_[static_cast<std::size_t>(n - 1)] + "   1.0E+00  9");
  EXPECT_NE(message.find("deck.dat:" + std::to_string(n) + ": card " + std::to_string(n) +
                         " columns 81-83"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("a card has 80 columns"), std::string::npos) << message;
}

TEST_F(BadDeckTest, ANonNumericField) {
  const int n = YCard(205);  // Y(205)-Y(209)
  std::string card = cards_[static_cast<std::size_t>(n - 1)];
  card.replace(14, 14, "  5.000000E+0X");  // Y(206) = ENE
  const std::string message = WithCard(n, card);
  EXPECT_NE(message.find("card " + std::to_string(n) + " columns 15-28 (Y(206))"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("'  5.000000E+0X'"), std::string::npos) << message;
  EXPECT_NE(message.find("expected 5E14.6 field: a number"), std::string::npos) << message;
}

TEST_F(BadDeckTest, AnIntegerThatIsNotRightJustified) {
  const int n = FindCard(cards_, "    238") + 1;  // KY(1)-KY(10)
  std::string card = cards_[static_cast<std::size_t>(n - 1)];
  card.replace(56, 7, " 5     ");  // KY(9) = 5, left-justified: Fortran reads 500000
  const std::string message = WithCard(n, card);
  EXPECT_NE(message.find("card " + std::to_string(n) + " columns 57-63 (KY(9))"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("right-justified"), std::string::npos) << message;
}

TEST_F(BadDeckTest, TooFewTableValues) {
  // Drop the last value card of the first table (C_x): its values run into the next control
  // card, which is then read as values until a field does not parse.
  const int control = FindCard(cards_, "    0    2    1    3    4");
  std::vector<std::string> c = cards_;
  c.erase(c.begin() + control + 3);  // the second of the two value cards
  const std::string message = Rejection(Join(c));
  EXPECT_NE(message.find("table 1 card"), std::string::npos) << message;
  EXPECT_NE(message.find("value"), std::string::npos) << message;
}

TEST_F(BadDeckTest, NonIncreasingBreakpoints) {
  const int control = FindCard(cards_, "    0    2    1    3    4");
  const int mach = control + 1;
  const std::string message = WithCard(mach, "         1.5         2.5         2.0");
  EXPECT_NE(message.find("table 1 card " + std::to_string(mach) + " columns 25-36"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("strictly increasing"), std::string::npos) << message;
}

TEST_F(BadDeckTest, ATableNumberOutOfRange) {
  const int n = FindCard(cards_, "      0     33") + 1;  // KY(21)-KY(30)
  std::string card = cards_[static_cast<std::size_t>(n - 1)];
  card.replace(0, 7, "     17");
  const std::string message = WithCard(n, card);
  EXPECT_NE(message.find("card " + std::to_string(n) + " columns 1-7 (KY(21) C_x table)"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("a table number from 1 to 13"), std::string::npos) << message;
}

TEST_F(BadDeckTest, ATableOfTheWrongShape) {
  const int n = FindCard(cards_, "      0     33") + 1;
  std::string card = cards_[static_cast<std::size_t>(n - 1)];
  card.replace(0, 7, "     13");  // C_x from the D(h) table: fine (1 variable <= 2)
  card.replace(7, 7, "      3");  // C_xp from C_y's 3-variable table: too many
  const std::string message = WithCard(n, card);
  EXPECT_NE(message.find("columns 8-14 (KY(22) C_xp table)"), std::string::npos) << message;
  EXPECT_NE(message.find("function of 3 variables"), std::string::npos) << message;
}

TEST_F(BadDeckTest, PhysicalChecksNameTheCardAndColumns) {
  const int n = YCard(230);  // Y(230)-Y(234)
  std::string card = cards_[static_cast<std::size_t>(n - 1)];
  card.replace(42, 14, "  0.000000E+00");  // Y(233) = m
  const std::string message = WithCard(n, card);
  EXPECT_NE(message.find("card " + std::to_string(n) + " columns 43-56 (Y(233) m (slug))"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("expected > 0"), std::string::npos) << message;
}

TEST_F(BadDeckTest, MissingTerminationCard) {
  std::vector<std::string> c = cards_;
  c.pop_back();
  const std::string message = Rejection(Join(c));
  EXPECT_NE(message.find("termination card"), std::string::npos) << message;
}

TEST_F(BadDeckTest, MissingBlankIntCard) {
  std::vector<std::string> c = cards_;
  c.erase(c.end() - 2);  // the blank INT card before the termination card
  const std::string message = Rejection(Join(c));
  EXPECT_NE(message.find("blank INT card"), std::string::npos) << message;
}

TEST_F(BadDeckTest, ControlsOutOfRange) {
  const int n = FindCard(cards_, "    238") + 1;  // KY(1)-KY(10)
  std::string card = cards_[static_cast<std::size_t>(n - 1)];
  card.replace(21, 7, "     18");  // KY(4) = N
  const std::string message = WithCard(n, card);
  EXPECT_NE(message.find("columns 22-28 (KY(4) N)"), std::string::npos) << message;
  EXPECT_NE(message.find("N = 19"), std::string::npos) << message;
}

TEST(LegacyDeckWindTest, LaunchWindMustMatchTheTables) {
  std::vector<std::string> cards = Cards(testing::ReadFile(Legacy("finner_rolls.dat")));
  const int first_int = FindCard(cards, "    238", 40);
  const int n = first_int + 5 + (227 - 200) / 5;  // Y(225)-Y(229)
  std::string card = cards[static_cast<std::size_t>(n - 1)];
  card.replace(28, 14, "  2.000000E+01");  // Y(227) = 20 ft/s, the table says 18.75
  cards[static_cast<std::size_t>(n - 1)] = card;
  const std::string message = Rejection(Join(cards));
  EXPECT_NE(message.find("columns 29-42 (Y(227) V_W (ft/s))"), std::string::npos) << message;
  EXPECT_NE(message.find("18.75 ft/s"), std::string::npos) << message;
}

}  // namespace
}  // namespace sixdof
