// LoadProblem / ParseProblem: syntax, names, types, required keys, --set; and the registry's
// scalar access by path (GetScalar / SetScalar), which --set, the optimizer and the fit share.

#include "sixdof/problem/load_problem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "sixdof/core/error.h"
#include "sixdof/problem/problem_schema.h"
#include "support/input_messages.h"

namespace sixdof {
namespace {

using testing::Contains;

/// Passes when `text` contains `part`.
// Line numbers matter: the tests below check them.
constexpr const char* kMinimal =
    "[vehicle]\n"                 // 1
    "mass_kg = 14.59\n"           // 2
    "inertia_x_kgm2 = 0.5\n"      // 3
    "inertia_y_kgm2 = 2\n"        // 4 (integer where a double is expected)
    "inertia_z_kgm2 = 2.0\n"      // 5
    "[aero]\n"                    // 6
    "reference_area_m2 = 0.01\n"  // 7
    "[termination]\n"             // 8
    "time_s = 10\n";              // 9

/// The issues of the InputError that ParseProblem throws; a test failure if it does not.
std::vector<InputIssue> IssuesOf(const std::string& text,
                                 const std::vector<std::string>& overrides = {}) {
  try {
    ParseProblem(text, "case.toml", overrides);
  } catch (const InputError& error) {
    return error.issues();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return {};
}

/// The single issue of the InputError; a test failure if there is not exactly one.
InputIssue OnlyIssue(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const std::vector<InputIssue> issues = IssuesOf(text, overrides);
  EXPECT_EQ(issues.size(), 1u);
  if (issues.size() != 1) {
    for (const InputIssue& issue : issues) ADD_FAILURE() << issue.Format();
  }
  return issues.empty() ? InputIssue{} : issues.front();
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// --- a good file -------------------------------------------------------------------------

TEST(LoadProblem, MinimalFileFillsDefaults) {
  const ProblemSpec spec = ParseProblem(kMinimal, "cases/brick.toml");
  EXPECT_EQ(spec.source_file, "cases/brick.toml");
  EXPECT_EQ(spec.problem.name, "brick");  // the stem
  EXPECT_EQ(spec.vehicle.mass_kg, 14.59);
  EXPECT_EQ(spec.vehicle.inertia_y_kgm2, 2.0);  // integer accepted
  EXPECT_EQ(spec.termination.time_s, 10.0);
  // Defaults.
  const ProblemSpec defaults;
  EXPECT_EQ(spec.earth.model, "wgs84");
  EXPECT_EQ(spec.earth.gm_m3ps2, defaults.earth.gm_m3ps2);
  EXPECT_EQ(spec.integrator.method, "dopri5");
  EXPECT_EQ(spec.integrator.max_steps, defaults.integrator.max_steps);
  EXPECT_EQ(spec.dynamics.orthogonality_iterations, 3);
  EXPECT_FALSE(spec.termination.altitude_m.has_value());
  EXPECT_TRUE(spec.wind.altitude_m.empty());
}

TEST(LoadProblem, RecordsSourceLinesOfKeysAndSections) {
  const ProblemSpec spec = ParseProblem(kMinimal, "case.toml");
  EXPECT_EQ(spec.source_lines.at("vehicle"), 1);
  EXPECT_EQ(spec.source_lines.at("vehicle.mass_kg"), 2);
  EXPECT_EQ(spec.source_lines.at("aero.reference_area_m2"), 7);
  EXPECT_EQ(spec.source_lines.at("termination.time_s"), 9);
  EXPECT_FALSE(spec.source_lines.contains("earth.model"));  // a default
}

TEST(LoadProblem, ExplicitNameAndEveryKind) {
  const std::string text = std::string(kMinimal) +
                           "[problem]\nname = \"Brick 1\"\n"
                           "[earth]\nmodel = \"sphere\"\nrotation = false\n"
                           "surface_gravity_mps2 = 9.80665\n"
                           "[dynamics]\northogonality_iterations = 5\n"
                           "[integrator]\nmax_steps = 123456789012\n"
                           "[wind]\nmodel = \"table\"\naltitude_m = [0, 1000.5]\n";
  const ProblemSpec spec = ParseProblem(text, "case.toml");
  EXPECT_EQ(spec.problem.name, "Brick 1");
  EXPECT_EQ(spec.earth.model, "sphere");
  EXPECT_FALSE(spec.earth.rotation);
  EXPECT_EQ(spec.earth.surface_gravity_mps2, 9.80665);
  EXPECT_EQ(spec.dynamics.orthogonality_iterations, 5);
  EXPECT_EQ(spec.integrator.max_steps, 123456789012L);
  EXPECT_EQ(spec.wind.altitude_m, (std::vector<double>{0.0, 1000.5}));
}

// --- syntax ------------------------------------------------------------------------------

TEST(LoadProblem, TomlSyntaxErrorNamesFileLineAndDescription) {
  const InputIssue issue = OnlyIssue("[vehicle]\nmass_kg = \n");
  EXPECT_EQ(issue.file, "case.toml");
  EXPECT_EQ(issue.line, 2);
  EXPECT_EQ(issue.value, "mass_kg =");
  const std::string message = issue.Format();
  EXPECT_TRUE(Contains(message, "case.toml:2: "));
  EXPECT_TRUE(Contains(message, "expected valid TOML: "));
  EXPECT_TRUE(Contains(message, "expected value"));  // toml++'s description
}

TEST(LoadProblem, DuplicateKeyIsASyntaxError) {
  const InputIssue issue = OnlyIssue(std::string(kMinimal) + "[vehicle]\n");
  EXPECT_EQ(issue.line, 10);
  EXPECT_TRUE(Contains(issue.Format(), "case.toml:10: "));
}

// --- unknown names -----------------------------------------------------------------------

TEST(LoadProblem, UnknownKeyListsTheSectionAndSuggestsTheNearest) {
  const InputIssue issue =
      OnlyIssue(Replace(kMinimal, "mass_kg = 14.59", "mas_kg = 14.59"), {"vehicle.mass_kg=14.59"});
  EXPECT_EQ(issue.Format(),
            "case.toml:2: vehicle.mas_kg = 14.59: expected one of: mass_kg, inertia_x_kgm2, "
            "inertia_y_kgm2, inertia_z_kgm2, cg_station_m, aft_station_m, nose_station_m; did "
            "you mean vehicle.mass_kg?");
}

TEST(LoadProblem, UnknownKeySuggestsTranspositionsAndTruncations) {
  EXPECT_TRUE(Contains(OnlyIssue(std::string(kMinimal) + "[earth]\nmodle = \"wgs84\"\n").Format(),
                       "did you mean earth.model?"));
  EXPECT_TRUE(
      Contains(OnlyIssue(std::string(kMinimal) + "[earth]\nsurface_gravity = 9.8\n").Format(),
               "did you mean earth.surface_gravity_mps2?"));
}

TEST(LoadProblem, KeyInTheWrongSectionSuggestsItsSection) {
  const std::vector<InputIssue> issues =
      IssuesOf(std::string(kMinimal) + "[earth]\nreference_area_m2 = 1\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].line, 11);
  EXPECT_TRUE(Contains(issues[0].Format(),
                       "earth.reference_area_m2 = 1: expected one of: "
                       "model, gravity, "));
  EXPECT_TRUE(Contains(issues[0].Format(), "did you mean aero.reference_area_m2?"));
}

TEST(LoadProblem, UnknownSectionListsSectionsAndSuggestsTheNearest) {
  const InputIssue issue = OnlyIssue(std::string(kMinimal) + "[atmosphre]\nmodel = \"us1976\"\n");
  EXPECT_EQ(issue.file, "case.toml");
  EXPECT_EQ(issue.line, 10);
  EXPECT_EQ(issue.key_path, "atmosphre");
  EXPECT_EQ(issue.Format(),
            "case.toml:10: atmosphre = [atmosphre]: expected a section: one of [problem], "
            "[earth], [atmosphere], [wind], [vehicle], [launcher], [aero], [initial], "
            "[dynamics], [integrator], [output], [termination], [analysis], [[motor]], "
      "[[upper_stage]]; did you "
            "mean [atmosphere]?");
}

TEST(LoadProblem, TopLevelKeySuggestsItsSection) {
  const InputIssue issue = OnlyIssue("gm_m3ps2 = 4e14\n" + std::string(kMinimal));
  EXPECT_EQ(issue.line, 1);
  EXPECT_TRUE(Contains(issue.Format(), "case.toml:1: gm_m3ps2 = 4e14: expected a section"));
  EXPECT_TRUE(Contains(issue.Format(), "did you mean earth.gm_m3ps2?"));
}

TEST(LoadProblem, SectionThatIsNotATable) {
  const InputIssue issue = OnlyIssue("wind = 3\n" + std::string(kMinimal));
  EXPECT_EQ(issue.Format(), "case.toml:1: wind = 3: expected a table [wind]");
}

TEST(LoadProblem, NestedTableIsAnUnknownKey) {
  const InputIssue issue = OnlyIssue(std::string(kMinimal) + "[earth.extra]\na = 1\n");
  EXPECT_EQ(issue.key_path, "earth.extra");
  EXPECT_TRUE(Contains(issue.Format(), "expected one of: model, gravity"));
}

// --- types -------------------------------------------------------------------------------

TEST(LoadProblem, StringWhereANumberIsExpected) {
  const InputIssue issue = OnlyIssue(Replace(kMinimal, "mass_kg = 14.59", "mass_kg = \"heavy\""));
  EXPECT_EQ(issue.file, "case.toml");
  EXPECT_EQ(issue.line, 2);
  EXPECT_EQ(issue.key_path, "vehicle.mass_kg");
  EXPECT_EQ(issue.value, "\"heavy\"");  // as written
  EXPECT_EQ(issue.Format(), "case.toml:2: vehicle.mass_kg = \"heavy\": expected a number (kg)");
}

TEST(LoadProblem, ValueAsWrittenKeepsItsSpellingAndNonAsciiText) {
  EXPECT_EQ(OnlyIssue(Replace(kMinimal, "mass_kg = 14.59", "mass_kg = \"schwér\"  # é")).value,
            "\"schwér\"");
  EXPECT_EQ(OnlyIssue(Replace(kMinimal, "time_s = 10", "time_s = 1979-05-27")).Format(),
            "case.toml:9: termination.time_s = 1979-05-27: expected a number (s)");
}

TEST(LoadProblem, StringOutsideItsAllowedSet) {
  const InputIssue issue = OnlyIssue(std::string(kMinimal) + "[earth]\nmodel = \"flat\"\n");
  EXPECT_EQ(issue.Format(),
            "case.toml:11: earth.model = \"flat\": expected one of \"wgs84\", \"sphere\"");
}

TEST(LoadProblem, NumberWhereAStringIsExpected) {
  const InputIssue issue = OnlyIssue(std::string(kMinimal) + "[integrator]\nmethod = 4\n");
  EXPECT_EQ(issue.Format(),
            "case.toml:11: integrator.method = 4: expected one of \"dopri5\", \"dop853\", \"rk4\", "
            "\"fnol3\"");
}

TEST(LoadProblem, FloatWhereAnIntegerIsExpected) {
  const InputIssue issue = OnlyIssue(std::string(kMinimal) + "[output]\nevery_steps = 2.5\n");
  EXPECT_EQ(issue.Format(), "case.toml:11: output.every_steps = 2.5: expected an integer");
}

TEST(LoadProblem, IntegerOutOfRangeOfAnInt) {
  const InputIssue issue =
      OnlyIssue(std::string(kMinimal) + "[dynamics]\northogonality_iterations = 3000000000\n");
  EXPECT_EQ(issue.Format(),
            "case.toml:11: dynamics.orthogonality_iterations = 3000000000: expected an integer "
            "from -2147483648 to 2147483647");
}

TEST(LoadProblem, StringWhereABoolIsExpected) {
  const InputIssue issue = OnlyIssue(std::string(kMinimal) + "[earth]\nrotation = \"no\"\n");
  EXPECT_EQ(issue.Format(), "case.toml:11: earth.rotation = \"no\": expected true or false");
}

TEST(LoadProblem, ArrayWithANonNumber) {
  const InputIssue issue =
      OnlyIssue(std::string(kMinimal) + "[wind]\naltitude_m = [0, \"high\", 2]\n");
  EXPECT_EQ(issue.Format(),
            "case.toml:11: wind.altitude_m = [0, \"high\", 2]: expected an array of numbers "
            "(m); element 1 is not a number");
}

TEST(LoadProblem, MultiLineValueIsQuotedOnOneLine) {
  const InputIssue issue =
      OnlyIssue(std::string(kMinimal) + "[wind]\naltitude_m = [\n  0,\n  \"high\",\n]\n");
  EXPECT_EQ(issue.line, 11);
  EXPECT_EQ(issue.value, "[0, \"high\"]");
}

TEST(LoadProblem, ScalarWhereAnArrayIsExpected) {
  const InputIssue issue = OnlyIssue(std::string(kMinimal) + "[wind]\nnorth_mps_table = 3\n");
  EXPECT_EQ(issue.Format(),
            "case.toml:11: wind.north_mps_table = 3: expected an array of numbers (m/s)");
}

// --- required keys -----------------------------------------------------------------------

TEST(LoadProblem, MissingRequiredKeysAreAllReported) {
  const std::vector<InputIssue> issues = IssuesOf("[vehicle]\nmass_kg = 1\n");
  std::vector<std::string> paths;
  for (const InputIssue& issue : issues) paths.push_back(issue.key_path);
  EXPECT_EQ(paths, (std::vector<std::string>{"vehicle.inertia_x_kgm2", "vehicle.inertia_y_kgm2",
                                             "vehicle.inertia_z_kgm2", "aero.reference_area_m2",
                                             "termination.time_s"}));
  ASSERT_FALSE(issues.empty());
  // Located at the line of the section when there is one.
  EXPECT_EQ(issues[0].Format(),
            "case.toml:1: vehicle.inertia_x_kgm2 (missing): expected a number (kg m^2); "
            "required");
  EXPECT_EQ(issues.back().Format(),
            "case.toml: termination.time_s (missing): expected a number (s); required");
}

TEST(LoadProblem, ReferenceLengthRequiredByAMomentCoefficient) {
  const std::string damped = Replace(kMinimal, "[aero]\n", "[aero]\npitch_damping_per_rad = -3\n");
  const InputIssue issue = OnlyIssue(damped);
  EXPECT_EQ(issue.key_path, "aero.reference_length_m");
  EXPECT_EQ(issue.line, 6);
  EXPECT_TRUE(Contains(issue.Format(),
                       "aero.reference_length_m (missing): expected a number (m); required "
                       "when a moment coefficient is non-zero"));
  // Not needed when that axis has its own length, nor when all moments are zero.
  EXPECT_NO_THROW(ParseProblem(
      Replace(damped, "[aero]\n", "[aero]\npitch_reference_length_m = 0.1\n"), "case.toml"));
  EXPECT_NO_THROW(ParseProblem(kMinimal, "case.toml"));
}

TEST(LoadProblem, EveryIssueIsCollectedInLineOrder) {
  std::string text = Replace(kMinimal, "mass_kg = 14.59\n", "");          // missing
  text = Replace(text, "inertia_x_kgm2 = 0.5", "inertia_x_kgm2 = true");  // type
  text += "[output]\nevery = 1\n";                                        // unknown
  const std::vector<InputIssue> issues = IssuesOf(text, {"nothing.here=1"});
  ASSERT_EQ(issues.size(), 4u);
  EXPECT_EQ(issues[0].key_path, "vehicle.inertia_x_kgm2");
  EXPECT_EQ(issues[0].line, 2);
  EXPECT_EQ(issues[1].key_path, "output.every");
  EXPECT_EQ(issues[1].line, 10);
  EXPECT_EQ(issues[2].key_path, "--set nothing.here");
  EXPECT_EQ(issues[3].key_path, "vehicle.mass_kg");
  try {
    ParseProblem(text, "case.toml", {"nothing.here=1"});
  } catch (const InputError& error) {
    EXPECT_TRUE(Contains(std::string(error.what()), "case.toml:2: vehicle.inertia_x_kgm2 = true"));
    EXPECT_TRUE(Contains(std::string(error.what()), "\ncase.toml:10: output.every = 1"));
  }
}

// --- --set -------------------------------------------------------------------------------

TEST(LoadProblemSet, NumberReplacesTheFileValue) {
  const ProblemSpec spec = ParseProblem(kMinimal, "case.toml", {"vehicle.mass_kg=20.5"});
  EXPECT_EQ(spec.vehicle.mass_kg, 20.5);
  EXPECT_EQ(spec.source_lines.at("vehicle.mass_kg"), 0);  // 0: from the command line
  EXPECT_EQ(ParseProblem(kMinimal, "case.toml", {" termination.time_s = 3 "}).termination.time_s,
            3.0);
  EXPECT_EQ(
      ParseProblem(kMinimal, "case.toml", {"termination.altitude_m=-1e3"}).termination.altitude_m,
      -1000.0);
}

TEST(LoadProblemSet, StringBareOrQuoted) {
  const ProblemSpec spec = ParseProblem(
      kMinimal, "case.toml",
      {"earth.model=sphere", "problem.name=\"run = 2\"", "problem.description=true story"});
  EXPECT_EQ(spec.earth.model, "sphere");
  EXPECT_EQ(spec.problem.name, "run = 2");
  EXPECT_EQ(spec.problem.description, "true story");
  EXPECT_EQ(ParseProblem(kMinimal, "case.toml", {"problem.name=true"}).problem.name, "true");
}

TEST(LoadProblemSet, BoolIntegerAndArray) {
  const ProblemSpec spec =
      ParseProblem(kMinimal, "case.toml",
                   {"earth.rotation=false", "output.every_steps=4", "wind.altitude_m=[0, 1e3]"});
  EXPECT_FALSE(spec.earth.rotation);
  EXPECT_EQ(spec.output.every_steps, 4);
  EXPECT_EQ(spec.wind.altitude_m, (std::vector<double>{0.0, 1000.0}));
}

TEST(LoadProblemSet, LastOverrideWins) {
  EXPECT_EQ(ParseProblem(kMinimal, "case.toml", {"vehicle.mass_kg=1", "vehicle.mass_kg=2"})
                .vehicle.mass_kg,
            2.0);
}

TEST(LoadProblemSet, SuppliesARequiredKey) {
  const ProblemSpec spec =
      ParseProblem(Replace(kMinimal, "time_s = 10\n", ""), "case.toml", {"termination.time_s=7"});
  EXPECT_EQ(spec.termination.time_s, 7.0);
}

TEST(LoadProblemSet, UnknownKey) {
  const InputIssue issue = OnlyIssue(kMinimal, {"vehicle.mas_kg=3"});
  EXPECT_EQ(issue.file, "");
  EXPECT_EQ(issue.key_path, "--set vehicle.mas_kg");
  EXPECT_EQ(issue.Format(),
            "--set vehicle.mas_kg = 3: expected one of: mass_kg, inertia_x_kgm2, inertia_y_kgm2, "
            "inertia_z_kgm2, cg_station_m, aft_station_m, nose_station_m; did you mean "
            "vehicle.mass_kg?");
  EXPECT_TRUE(Contains(OnlyIssue(kMinimal, {"vehicel.mass_kg=3"}).Format(),
                       "did you mean vehicle.mass_kg?"));
  EXPECT_TRUE(Contains(OnlyIssue(kMinimal, {"mass_kg=3"}).Format(),
                       "--set mass_kg = 3: expected a section: one of [problem]"));
  EXPECT_TRUE(
      Contains(OnlyIssue(kMinimal, {"mass_kg=3"}).Format(), "did you mean vehicle.mass_kg?"));
}

TEST(LoadProblemSet, WrongTypeAndMalformedEntries) {
  EXPECT_EQ(OnlyIssue(kMinimal, {"vehicle.mass_kg=heavy"}).Format(),
            "--set vehicle.mass_kg = heavy: expected a number (kg)");
  EXPECT_EQ(OnlyIssue(kMinimal, {"earth.model=flat"}).Format(),
            "--set earth.model = flat: expected one of \"wgs84\", \"sphere\"");
  EXPECT_EQ(OnlyIssue(kMinimal, {"earth.rotation=1"}).Format(),
            "--set earth.rotation = 1: expected true or false");
  EXPECT_EQ(OnlyIssue(kMinimal, {"vehicle.mass_kg"}).Format(),
            "--set vehicle.mass_kg (missing): expected key.path=value");
  EXPECT_EQ(OnlyIssue(kMinimal, {"vehicle.mass_kg="}).Format(),
            "--set vehicle.mass_kg (missing): expected a number (kg)");
}

// --- files -------------------------------------------------------------------------------

class LoadProblemFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("sixdof_load_problem_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path Write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  std::filesystem::path dir_;
};

TEST_F(LoadProblemFile, ReadsAFileAndAppliesOverrides) {
  const std::filesystem::path path = Write("spinning_brick.toml", kMinimal);
  const ProblemSpec spec = LoadProblem(path, {"vehicle.mass_kg=2"});
  EXPECT_EQ(spec.source_file, path.string());
  EXPECT_EQ(spec.problem.name, "spinning_brick");
  EXPECT_EQ(spec.vehicle.mass_kg, 2.0);
}

TEST_F(LoadProblemFile, MessagesNameTheFile) {
  const std::filesystem::path path = Write("bad.toml", Replace(kMinimal, "14.59", "\"x\""));
  try {
    LoadProblem(path);
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              path.string() + ":2: vehicle.mass_kg = \"x\": expected a number (kg)");
  }
}

TEST_F(LoadProblemFile, MissingFile) {
  const std::filesystem::path path = dir_ / "absent.toml";
  try {
    LoadProblem(path);
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    ASSERT_EQ(error.issues().size(), 1u);
    EXPECT_EQ(error.issues()[0].file, path.string());
    EXPECT_TRUE(Contains(std::string(error.what()), "expected an existing problem file"));
  }
  EXPECT_THROW(LoadProblem(dir_), InputError);  // a directory
}

// --- the registry ------------------------------------------------------------------------

TEST(ProblemSchema, PathsAreUniqueAndGroupedBySectionInSpecOrder) {
  std::set<std::string_view> paths;
  for (const KeyInfo& key : ProblemKeys()) {
    EXPECT_TRUE(paths.insert(key.path).second) << key.path;
    EXPECT_FALSE(key.doc.empty()) << key.path;
    EXPECT_EQ(FindKey(key.path), &key);
  }
  EXPECT_EQ(ProblemSections(), (std::vector<std::string_view>{
                                   "problem", "earth", "atmosphere", "wind", "vehicle",
                                   "launcher", "aero", "initial", "dynamics", "integrator",
                                   "output", "termination", "analysis"}));
  EXPECT_EQ(FindKey("vehicle.nothing"), nullptr);
}

TEST(ProblemSchema, DefaultStringsAreAllowedValues) {
  const ProblemSpec spec;
  for (const KeyInfo& key : ProblemKeys()) {
    const auto& allowed = key.rule.allowed;
    if (key.rule.kind != ValueKind::kString || allowed.empty()) continue;
    const std::string value = std::get<std::string>(key.get(&spec));
    EXPECT_NE(std::find(allowed.begin(), allowed.end(), value), allowed.end()) << key.path;
  }
}

TEST(ProblemSchema, NumericScalarPaths) {
  const std::vector<std::string_view> paths = NumericScalarPaths();
  auto has = [&](std::string_view p) {
    return std::find(paths.begin(), paths.end(), p) != paths.end();
  };
  EXPECT_TRUE(has("vehicle.mass_kg"));
  EXPECT_TRUE(has("termination.altitude_m"));  // optional double
  EXPECT_TRUE(has("output.every_steps"));      // int
  EXPECT_TRUE(has("integrator.max_steps"));    // long
  EXPECT_FALSE(has("earth.model"));
  EXPECT_FALSE(has("earth.rotation"));
  EXPECT_FALSE(has("wind.altitude_m"));
  const ProblemSpec spec;
  for (std::string_view path : paths) EXPECT_NO_THROW(GetScalar(spec, path)) << path;
}

TEST(ProblemSchema, GetAndSetScalar) {
  ProblemSpec spec = ParseProblem(kMinimal, "case.toml");
  EXPECT_EQ(GetScalar(spec, "vehicle.mass_kg"), 14.59);
  SetScalar(spec, "aero.pitch_damping_per_rad", -4.5);
  EXPECT_EQ(spec.aero.pitch_damping_per_rad, -4.5);
  EXPECT_EQ(GetScalar(spec, "termination.altitude_m"), std::nullopt);
  SetScalar(spec, "termination.altitude_m", 100.0);
  EXPECT_EQ(spec.termination.altitude_m, 100.0);
  EXPECT_EQ(GetScalar(spec, "termination.altitude_m"), 100.0);
  SetScalar(spec, "output.every_steps", 7.0);
  EXPECT_EQ(spec.output.every_steps, 7);
  SetScalar(spec, "integrator.max_steps", 1e12);
  EXPECT_EQ(spec.integrator.max_steps, 1000000000000L);
  EXPECT_EQ(GetScalar(spec, "integrator.max_steps"), 1e12);
}

TEST(ProblemSchema, SetScalarRejectsBadPathsAndValues) {
  ProblemSpec spec;
  try {
    SetScalar(spec, "vehicle.mas_kg", 1.0);
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "vehicle.mas_kg = 1.0: expected a numeric problem key; did you mean "
              "vehicle.mass_kg?");
  }
  try {
    SetScalar(spec, "earth.model", 1.0);
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_TRUE(Contains(std::string(error.what()),
                         "expected a numeric problem key (earth.model takes one of"));
  }
  EXPECT_THROW(GetScalar(spec, "earth.rotation"), InputError);
  EXPECT_THROW(GetScalar(spec, "nothing"), InputError);
  EXPECT_THROW(SetScalar(spec, "output.every_steps", 2.5), InputError);
  EXPECT_THROW(SetScalar(spec, "output.every_steps", 3e9), InputError);
  EXPECT_THROW(SetScalar(spec, "integrator.max_steps", 1e19), InputError);
  EXPECT_EQ(spec.output.every_steps, ProblemSpec().output.every_steps);  // unchanged
}

}  // namespace
}  // namespace sixdof
