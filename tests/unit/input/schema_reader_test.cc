// The generic reader, writer and FORMAT blocks on a file kind built only for this test: a
// Monte-Carlo-like campaign (a base document in a subtree, dispersed inputs with a
// distribution and nested [[dispersion.point]] tables, a correlation matrix, limits). It
// needs nothing but a spec struct and a schema: what the next file kind will need.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sixdof/core/error.h"
#include "sixdof/input/document.h"
#include "sixdof/input/format_page.h"
#include "sixdof/input/schema_builders.h"
#include "sixdof/input/schema_reader.h"
#include "sixdof/input/schema_writer.h"
#include "support/input_messages.h"

namespace sixdof {
namespace {

using namespace std::string_view_literals;

enum class Distribution { kNormal, kUniform, kTable };

struct PointSpec {
  double value = 0.0;
  double weight = 1.0;
};

struct DispersionSpec {
  std::string path;
  Distribution distribution = Distribution::kNormal;
  std::optional<double> sigma;
  double lower = 0.0;
  std::vector<PointSpec> points;
  int line = 0;
};

struct InnerSpec {
  double mass_kg = 1.0;
};

struct LimitSpec {
  int max_failures = 0;
};

struct CampaignSpec {
  std::string name;
  long runs = 100;
  std::uint64_t seed = 1;
  std::vector<std::vector<double>> correlation;
  std::vector<DispersionSpec> dispersions;
  InnerSpec base;
  LimitSpec limits;
};

constexpr std::array kDistributions = {std::pair{"normal"sv, Distribution::kNormal},
                                       std::pair{"uniform"sv, Distribution::kUniform},
                                       std::pair{"table"sv, Distribution::kTable}};

const Schema& PointSchema() {
  static const Schema schema = SchemaOf<PointSpec>(
      "[[dispersion.point]] table",
      {Key<&PointSpec::value>("value", "", "a tabulated value").Require(kRequired),
       Key<&PointSpec::weight>("weight", "", "its weight").Check({Finite(), Greater(0.0)})});
  return schema;
}

bool IsNormal(const DispersionSpec& d) { return d.distribution == Distribution::kNormal; }

void FinishDispersion(void* item, ReadScope& scope) {
  DispersionSpec& d = As<DispersionSpec>(item);
  d.line = scope.line();
  if (d.distribution == Distribution::kTable && d.points.empty()) {
    scope.Issue("point", "[[dispersion.point]] tables for a table distribution");
  }
}

const Schema& DispersionSchema() {
  using D = DispersionSpec;
  static const Schema schema = SchemaOf<D>(
      "[[dispersion]] table",
      {Key<&D::path>("path", "", "the dispersed input").Require(kRequired),
       EnumKey<&kDistributions, &D::distribution>("distribution", "its distribution"),
       Key<&D::sigma>("sigma", "", "normal: standard deviation")
           .Check({Finite(), Greater(0.0)})
           .Require({&RequirementOf<D, &IsNormal>, "for a normal distribution"}),
       Key<&D::lower>("lower", "", "uniform: lower end").Check({Finite()})},
      {ArrayOf<&D::points>("point", PointSchema(), "a tabulated point")}, &FinishDispersion);
  return schema;
}

const Schema& InnerSchema() {
  static const Schema schema = SchemaOf<InnerSpec>(
      "inner",
      {Key<&InnerSpec::mass_kg>("vehicle.mass_kg", "kg", "mass").Check({Finite(), Greater(0.0)})});
  return schema;
}

const Schema& LimitSchema() {
  static const Schema schema = SchemaOf<LimitSpec>(
      "[limits] table",
      {Key<&LimitSpec::max_failures>("max_failures", "", "failed runs allowed").Check({AtLeast(0)})});
  return schema;
}

const Schema& CampaignSchema() {
  using C = CampaignSpec;
  static const Schema schema = [] {
    SchemaTable base = SubtreeOf<&C::base>(
        "base", InnerSchema(), "the base document",
        [](void* object, const InputNode& node, ReadScope& scope) {
          ReadTable(InnerSchema(), node, &As<C>(object).base, scope);
          FinishTable(InnerSchema(), &As<C>(object).base, scope);
        });
    return SchemaOf<C>(
        "campaign",
        {Key<&C::name>("campaign.name", "", "its name").Require(kRequired),
         Key<&C::runs>("campaign.runs", "", "number of runs").Check({AtLeast(1), AtMost(1000000)}),
         Key<&C::seed>("campaign.seed", "", "random seed"),
         Key<&C::correlation>("correlation.matrix", "", "correlation of the dispersions")
             .Check({Finite(), AtLeast(-1.0), AtMost(1.0)})},
        {ArrayOf<&C::dispersions>("dispersion", DispersionSchema(), "a dispersed input")
             .AtLeastOne("with a path"),
         std::move(base), SectionOf<&C::limits>("limits", LimitSchema(), "limits of the campaign")});
  }();
  return schema;
}

// Line numbers matter: the tests check them.
constexpr const char* kGood =
    "[campaign]\n"                          // 1
    "name = \"c1\"\n"                       // 2
    "runs = 500\n"                          // 3
    "[correlation]\n"                       // 4
    "matrix = [[1, 0.5], [0.5, 1]]\n"       // 5
    "[[dispersion]]\n"                      // 6
    "path = \"vehicle.mass_kg\"\n"          // 7
    "sigma = 0.1\n"                         // 8
    "[[dispersion]]\n"                      // 9
    "path = \"aero.cx.scale\"\n"            // 10
    "distribution = \"table\"\n"            // 11
    "[[dispersion.point]]\n"                // 12
    "value = 0.9\n"                         // 13
    "[[dispersion.point]]\n"                // 14
    "value = 1.1\n"                         // 15
    "weight = 2\n"                          // 16
    "[base.vehicle]\n"                      // 17
    "mass_kg = 2.5\n"                       // 18
    "[limits]\n"                            // 19
    "max_failures = 3\n";                   // 20

/// Reads a campaign text as a loader would: document, keys, --set, required keys.
CampaignSpec Read(const std::string& text, const std::vector<std::string>& set = {}) {
  const InputDocument document = ParseInputDocument(text, "c.toml");
  if (document.syntax_issue) throw InputError(*document.syntax_issue);
  CampaignSpec spec;
  ReadContext context("c.toml");
  ReadScope scope(context, "", 0);
  ReadTable(CampaignSchema(), document.root, &spec, scope);
  for (const std::string& entry : set) {
    if (const auto split = SplitSetEntry(entry, context)) {
      ApplySetValue(CampaignSchema(), *split, &spec, scope);
    }
  }
  FinishTable(CampaignSchema(), &spec, scope);
  ThrowIfIssues(context);
  return spec;
}

std::string Messages(const std::string& text, const std::vector<std::string>& set = {}) {
  return testing::FormatIssues(testing::IssuesOf([&] { Read(text, set); }));
}

std::string Replace(const std::string& text, const std::string& from, const std::string& to) {
  return testing::ReplaceFirst(text, from, to);
}

TEST(SchemaReader, NestedArraysOfTablesMatrixAndSubtree) {
  const CampaignSpec spec = Read(kGood);
  EXPECT_EQ(spec.name, "c1");
  EXPECT_EQ(spec.runs, 500);
  EXPECT_EQ(spec.seed, 1u);  // the default
  EXPECT_EQ(spec.correlation, (std::vector<std::vector<double>>{{1.0, 0.5}, {0.5, 1.0}}));
  ASSERT_EQ(spec.dispersions.size(), 2u);
  EXPECT_EQ(spec.dispersions[0].sigma, 0.1);
  EXPECT_EQ(spec.dispersions[0].line, 6);
  EXPECT_EQ(spec.dispersions[1].distribution, Distribution::kTable);
  ASSERT_EQ(spec.dispersions[1].points.size(), 2u);
  EXPECT_EQ(spec.dispersions[1].points[1].value, 1.1);
  EXPECT_EQ(spec.dispersions[1].points[1].weight, 2.0);
  EXPECT_EQ(spec.dispersions[1].points[0].weight, 1.0);
  EXPECT_EQ(spec.base.mass_kg, 2.5);
  EXPECT_EQ(spec.limits.max_failures, 3);
  EXPECT_EQ(Messages(Replace(kGood, "max_failures = 3", "max_failures = -1")),
            "c.toml:20: limits.max_failures = -1: expected an integer >= 0\n");
}

TEST(SchemaReader, UnknownNamesAtEveryDepthGetTheNearestName) {
  EXPECT_EQ(Messages(Replace(kGood, "weight = 2", "wieght = 2")),
            "c.toml:16: dispersion[2].point[2].wieght = 2: expected one of: value, weight; "
            "did you mean dispersion[2].point[2].weight?\n");
  EXPECT_EQ(Messages(Replace(kGood, "[correlation]", "[corelation]")),
            "c.toml:4: corelation = [corelation]: expected a section: one of [campaign], "
            "[correlation], [[dispersion]], [base], [limits]; did you mean [correlation]?\n");
  EXPECT_EQ(Messages(Replace(kGood, "[[dispersion.point]]\nvalue = 0.9",
                             "[[dispersion.pont]]\nvalue = 0.9")),
            "c.toml:12: dispersion[2].pont = [[dispersion.pont]]: expected one of: path, "
            "distribution, sigma, lower, [[dispersion.point]]; did you mean "
            "[[dispersion.point]]?\n");
  // The subtree's own keys, with the display path of the file.
  EXPECT_EQ(Messages(Replace(kGood, "mass_kg = 2.5", "mas_kg = 2.5")),
            "c.toml:18: base.vehicle.mas_kg = 2.5: expected one of: mass_kg; did you mean "
            "base.vehicle.mass_kg?\n");
}

TEST(SchemaReader, TypesChecksAndRequiredKeysAllAtOnceInLineOrder) {
  std::string text = Replace(kGood, "name = \"c1\"\n", "");  // required
  text = Replace(text, "runs = 500", "runs = 0");              // >= 1
  text = Replace(text, "[0.5, 1]]", "[0.5, 2]]");              // <= 1
  text = Replace(text, "sigma = 0.1", "sigma = \"wide\"\ndistribution = \"normall\"");
  text = Replace(text, "weight = 2", "weight = -2");           // > 0
  text = Replace(text, "value = 0.9\n", "");                   // an item's required key
  text = Replace(text, "mass_kg = 2.5", "mass_kg = inf");      // finite
  EXPECT_EQ(Messages(text),
            "c.toml:1: campaign.name (missing): expected a string; required\n"
            "c.toml:2: campaign.runs = 0: expected an integer from 1 to 1000000\n"
            "c.toml:4: correlation.matrix = [[1, 0.5], [0.5, 2]]: expected an array of rows, "
            "each an array of finite numbers from -1 to 1\n"
            "c.toml:7: dispersion[1].sigma = \"wide\": expected a finite number > 0\n"
            "c.toml:8: dispersion[1].distribution = \"normall\": expected one of \"normal\", "
            "\"uniform\", \"table\"\n"
            "c.toml:12: dispersion[2].point[1].value (missing): expected a number; required\n"
            "c.toml:15: dispersion[2].point[2].weight = -2: expected a finite number > 0\n"
            "c.toml:17: base.vehicle.mass_kg = inf: expected a finite number > 0 (kg)\n");
}

TEST(SchemaReader, ConditionalRequirementAndItemChecks) {
  const std::string no_sigma = Replace(kGood, "sigma = 0.1\n", "");
  EXPECT_EQ(Messages(no_sigma), "c.toml:6: dispersion[1].sigma (missing): expected a finite "
                                "number > 0; required for a normal distribution\n");
  const std::string no_points =
      Replace(kGood, "[[dispersion.point]]\nvalue = 0.9\n[[dispersion.point]]\nvalue = 1.1\nweight = 2\n", "");
  EXPECT_EQ(Messages(no_points), "c.toml:9: dispersion[2].point (missing): expected "
                                 "[[dispersion.point]] tables for a table distribution\n");
  EXPECT_EQ(Messages("[campaign]\nname = \"x\"\n"),
            "c.toml: dispersion (missing): expected one or more [[dispersion]] tables with a "
            "path; required\n");
  // A table where a key's value is expected: the value as written is the table's header.
  EXPECT_EQ(Messages(Replace(kGood, "runs = 500\n", "") + "[campaign.runs]\nx = 1\n"),
            "c.toml:20: campaign.runs = [campaign.runs]: expected an integer from 1 to "
            "1000000\n");
}

TEST(SchemaReader, WrongShapesOfTables) {
  EXPECT_NE(Messages("campaign = 3\n[[dispersion]]\npath = \"p\"\nsigma = 1\n")
                .find("c.toml:1: campaign = 3: expected a table [campaign]"),
            std::string::npos);
  EXPECT_NE(Messages("dispersion = 3\n[campaign]\nname = \"x\"\n")
                .find("c.toml:1: dispersion = 3: expected an array of tables [[dispersion]]"),
            std::string::npos);
}

TEST(SchemaReader, SetEntriesReachKeysAndAreNamedAsSet) {
  EXPECT_EQ(Read(kGood, {"campaign.runs=7"}).runs, 7);
  EXPECT_EQ(Read(Replace(kGood, "name = \"c1\"\n", ""), {"campaign.name=bare words"}).name,
            "bare words");
  EXPECT_EQ(Messages(kGood, {"campaign.rnus=7"}),
            "--set campaign.rnus = 7: expected one of: name, runs, seed; did you mean "
            "campaign.runs?\n");
  EXPECT_EQ(Messages(kGood, {"campaign.runs=0"}),
            "--set campaign.runs = 0: expected an integer from 1 to 1000000\n");
  EXPECT_EQ(Messages(kGood, {"campaign.runs=5\n[campaign]\nruns = 9"}),
            "--set campaign.runs = 5\\n[campaign]\\nruns = 9: expected a value on one line (one "
            "TOML value, or a bare string)\n");
}

TEST(SchemaWriter, ResolvedCopyReadsBackTheSameSpec) {
  CampaignSpec spec = Read(kGood);
  spec.seed = 18446744073709551615u >> 1;
  spec.dispersions[0].lower = -0.0;
  const std::string text = FormatSchemaTables(CampaignSchema(), &spec);
  EXPECT_NE(text.find("\n[[dispersion.point]]\nvalue = 0.9  # a tabulated value\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("\n[base.vehicle]\nmass_kg = 2.5  # mass [kg]\n"), std::string::npos) << text;
  const CampaignSpec again = Read(text);
  EXPECT_EQ(DifferingPaths(CampaignSchema(), &spec, &again), std::vector<std::string>{});
  // And the comparison sees a difference at any depth.
  CampaignSpec other = again;
  other.dispersions[1].points[1].weight = 3.0;
  other.base.mass_kg = 2.0;
  other.limits.max_failures = 1;
  EXPECT_EQ(DifferingPaths(CampaignSchema(), &spec, &other),
            (std::vector<std::string>{"dispersion[2].point[2].weight", "base.vehicle.mass_kg",
                                      "limits.max_failures"}));
}

TEST(FormatPage, BlocksOfEveryTableOfKeysAndTheirMarkers) {
  const std::vector<FormatBlock> blocks = FormatBlocks(CampaignSchema());
  std::vector<std::string> names;
  for (const FormatBlock& block : blocks) names.push_back(block.name);
  EXPECT_EQ(names, (std::vector<std::string>{"campaign", "correlation", "dispersion",
                                             "dispersion.point", "limits"}));
  EXPECT_NE(blocks[2].markdown.find("| `sigma` | number, optional | required for a normal "
                                    "distribution | | normal: standard deviation |"),
            std::string::npos)
      << blocks[2].markdown;
  std::vector<std::string> problems;
  const std::string page = "# Campaign\n<!-- keys: campaign -->\nold\n<!-- end keys -->\n"
                           "<!-- keys: nothing -->\n<!-- end keys -->\n";
  const std::string regenerated = RegenerateFormatPage(page, CampaignSchema(), &problems);
  EXPECT_NE(regenerated.find("<!-- keys: campaign -->\n| key | type |"), std::string::npos);
  EXPECT_EQ(regenerated.find("old"), std::string::npos);
  EXPECT_NE(regenerated.find("\n## [dispersion.point]\n"), std::string::npos);  // appended
  EXPECT_EQ(problems.size(), 5u);  // "nothing" is unknown; four blocks were missing
}

}  // namespace
}  // namespace sixdof
