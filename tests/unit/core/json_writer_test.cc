// JsonWriter (core/json_writer.h) over nlohmann::json: the layout of the result files, numbers
// that read back to the same double, and misuse refused instead of written as invalid JSON.

#include "sixdof/core/json_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace sixdof {
namespace {

TEST(JsonWriter, MembersInTheOrderWrittenWithTwoSpaceIndentation) {
  JsonWriter j;
  j.BeginObject().String("status", "completed").Integer("steps", 52);
  j.BeginArray("values").Number(1.5).Number(-2.0).EndArray();
  j.BeginObject("empty").EndObject().BeginArray("none").EndArray();
  j.Bool("ok", true).Null("missing").EndObject();
  EXPECT_EQ(j.str(),
            "{\n  \"status\": \"completed\",\n  \"steps\": 52,\n  \"values\": [\n    1.5,\n    -2.0\n  ],\n"
            "  \"empty\": {},\n  \"none\": [],\n  \"ok\": true,\n  \"missing\": null\n}\n");
}

TEST(JsonWriter, EveryFiniteDoubleReadsBackBitForBitAndANonFiniteOneIsNull) {
  const double values[] = {0.1, 1.0 / 3.0, 6.02214076e23, 5e-324, -1.7976931348623157e308,
                           3.636747142223844e-36, 0.0, -0.0};
  JsonWriter j;
  j.BeginArray();
  for (double v : values) j.Number(v);
  j.Number(std::nan("")).Number(std::numeric_limits<double>::infinity()).EndArray();
  const nlohmann::json back = nlohmann::json::parse(j.str());
  ASSERT_EQ(back.size(), std::size(values) + 2);
  for (std::size_t i = 0; i < std::size(values); ++i) {
    const double read = back[i].get<double>();
    EXPECT_EQ(std::memcmp(&read, &values[i], sizeof read), 0) << values[i];
  }
  EXPECT_TRUE(back[std::size(values)].is_null());
  EXPECT_TRUE(back[std::size(values) + 1].is_null());
}

TEST(JsonWriter, StringsAreEscapedAndAnInvalidByteIsReplaced) {
  JsonWriter j;
  j.BeginObject().String("name", "a\"b\\c\n\t\x01").String("bad", "x\xff y").EndObject();
  const nlohmann::json back = nlohmann::json::parse(j.str());
  EXPECT_EQ(back["name"], "a\"b\\c\n\t\x01");
  EXPECT_EQ(back["bad"], "x\xEF\xBF\xBD y");  // U+FFFD
}

TEST(JsonWriter, AMemberWrittenTwiceOrAnUnmatchedEndIsAProgrammingError) {
  JsonWriter twice;
  twice.BeginObject().Number("a", 1.0);
  EXPECT_THROW(twice.Number("a", 2.0), std::logic_error);
  JsonWriter unmatched;
  unmatched.BeginObject();
  EXPECT_THROW(unmatched.EndArray(), std::logic_error);
  JsonWriter second;
  second.BeginObject().EndObject();
  EXPECT_THROW(second.BeginObject(), std::logic_error);
}

}  // namespace
}  // namespace sixdof
