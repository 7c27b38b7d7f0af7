// The document tree: what every reader walks instead of the TOML library.

#include "sixdof/input/document.h"

#include <gtest/gtest.h>

#include <string>

namespace sixdof {
namespace {

const InputNode& Member(const InputNode& table, const std::string& key) {
  const InputNode* node = table.Find(key);
  EXPECT_NE(node, nullptr) << key;
  static const InputNode none;
  return node != nullptr ? *node : none;
}

constexpr const char* kText =
    "title = \"run é\"\n"               // 1
    "[vehicle]\n"                       // 2
    "mass_kg = 1_000.5  # comment\n"    // 3
    "count = 7\n"                       // 4
    "[aero.cx]\n"                       // 5
    "mach = [\n"                        // 6
    "  0.5,\n"                          // 7
    "  2,\n"                            // 8
    "]\n"                               // 9
    "[[item]]\n"                        // 10
    "flag = true\n"                     // 11
    "[[item]]\n"                        // 12
    "when = 1979-05-27\n"               // 13
    "inline = { b = 2, a = \"x\" }\n";  // 14

TEST(InputDocument, TablesArraysAndScalarsWithLinesAndTextAsWritten) {
  const InputDocument document = ParseInputDocument(kText, "case.toml");
  ASSERT_FALSE(document.syntax_issue.has_value());
  const InputNode& root = document.root;
  // Tables in key order.
  ASSERT_EQ(root.members.size(), 4u);
  EXPECT_EQ(root.members[0].key, "aero");
  EXPECT_EQ(root.members[3].key, "vehicle");
  const InputNode& vehicle = Member(root, "vehicle");
  EXPECT_TRUE(vehicle.IsTable());
  EXPECT_TRUE(vehicle.from_header);
  EXPECT_EQ(vehicle.line, 2);
  EXPECT_EQ(vehicle.text, "[vehicle]");
  const InputNode& mass = Member(vehicle, "mass_kg");
  EXPECT_EQ(mass.kind, NodeKind::kFloat);
  EXPECT_EQ(mass.Number(), 1000.5);
  EXPECT_EQ(mass.line, 3);
  EXPECT_EQ(mass.column, 11);
  EXPECT_EQ(mass.text, "1_000.5");  // as written, not re-formatted
  EXPECT_EQ(Member(vehicle, "count").kind, NodeKind::kInteger);
  EXPECT_EQ(Member(vehicle, "count").integer_value, 7);
  EXPECT_EQ(Member(root, "title").string_value, "run é");
  EXPECT_EQ(Member(root, "title").text, "\"run é\"");
  const InputNode& mach = Member(Member(Member(root, "aero"), "cx"), "mach");
  ASSERT_TRUE(mach.IsArray());
  EXPECT_EQ(mach.items.size(), 2u);
  EXPECT_EQ(mach.text, "[0.5, 2]");  // spans lines: rendered on one
  EXPECT_EQ(Member(Member(root, "aero"), "cx").text, "[aero.cx]");
  const InputNode& items = Member(root, "item");
  ASSERT_TRUE(items.IsArrayOfTables());
  ASSERT_EQ(items.items.size(), 2u);
  EXPECT_EQ(items.items[0].text, "[[item]]");
  EXPECT_EQ(items.items[1].line, 12);
  EXPECT_TRUE(Member(items.items[0], "flag").bool_value);
  EXPECT_EQ(Member(items.items[1], "when").kind, NodeKind::kDateTime);
  EXPECT_EQ(Member(items.items[1], "when").text, "1979-05-27");
  const InputNode& inline_table = Member(items.items[1], "inline");
  EXPECT_FALSE(inline_table.from_header);
  EXPECT_EQ(inline_table.text, "{ b = 2, a = \"x\" }");
}

TEST(InputDocument, SyntaxIssueNamesTheLineAndItsText) {
  const InputDocument document = ParseInputDocument("[a]\nx = \n", "bad.toml");
  ASSERT_TRUE(document.syntax_issue.has_value());
  EXPECT_EQ(document.syntax_issue->file, "bad.toml");
  EXPECT_EQ(document.syntax_issue->line, 2);
  EXPECT_EQ(document.syntax_issue->value, "x =");
  EXPECT_NE(document.syntax_issue->expected.find("valid TOML: "), std::string::npos);
}

TEST(InputDocument, ByteOrderMarkIsSkipped) {
  const InputDocument document = ParseInputDocument("\xEF\xBB\xBFkey = 1.50\n", "bom.toml");
  ASSERT_FALSE(document.syntax_issue.has_value());
  ASSERT_EQ(document.root.members.size(), 1u);
  EXPECT_EQ(document.root.members[0].key, "key");
  EXPECT_EQ(document.root.members[0].value.text, "1.50");  // columns not shifted by the mark
  EXPECT_EQ(document.root.members[0].column, 1);
}

TEST(InputDocument, OneValueOnOneLine) {
  ASSERT_TRUE(ParseInputValue("1.5").has_value());
  EXPECT_EQ(ParseInputValue("1.5")->Number(), 1.5);
  EXPECT_EQ(ParseInputValue("[0, 1e3]")->items.size(), 2u);
  EXPECT_EQ(ParseInputValue("\"a b\"")->string_value, "a b");
  EXPECT_FALSE(ParseInputValue("sphere").has_value());  // not TOML: the caller's bare string
  EXPECT_FALSE(ParseInputValue("").has_value());
  EXPECT_FALSE(ParseInputValue("{ a = 1 }").has_value());
  EXPECT_FALSE(ParseInputValue("1.6\n[vehicle]\nmass_kg = -1").has_value());
  EXPECT_FALSE(ParseInputValue("1.6\nw = 2").has_value());
}

}  // namespace
}  // namespace sixdof
