// Tests of the comparator's private JSON reader and writer.
#include "json.h"

#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace gamecam::render {
namespace {

TEST(Json, QuotesWhatWouldBreakAString) {
  EXPECT_EQ(json::quote("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\u0001\"");
  EXPECT_EQ(json::quote("Grüße"), "\"Grüße\"");
}

TEST(Json, ReadsBackWhatItWrites) {
  const std::string text = "{\"s\": " + json::quote("x\"\\\ty") +
                           ", \"n\": " + json::number(0.0020833333333333333) +
                           ", \"a\": [1, -2.5e3, true, null]}";
  const json::Value v = json::parse(text);
  EXPECT_EQ(v["s"].str(), "x\"\\\ty");
  EXPECT_EQ(v["n"].num(), 0.0020833333333333333);
  ASSERT_EQ(v["a"].array.size(), 4u);
  EXPECT_EQ(v["a"].array[1].num(), -2500.0);
  EXPECT_TRUE(v["a"].array[2].boolean);
  EXPECT_EQ(v["a"].array[3].type, json::Value::Type::Null);
  EXPECT_EQ(v["missing"]["deeper"].str("none"), "none");
}

TEST(Json, DecodesUnicodeEscapes) {
  EXPECT_EQ(json::parse("\"\\u00fc\\ud83d\\ude00\"").str(), "ü\xF0\x9F\x98\x80");
}

TEST(Json, NamesTheLineAndColumnOfAnError) {
  try {
    json::parse("{\n  \"a\": 1,\n  \"b\" 2\n}");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "line 3, column 7: expected ':' after a member name");
  }
  EXPECT_THROW(json::parse("{\"a\": 1} x"), std::runtime_error);
  EXPECT_THROW(json::parse("[1, 2"), std::runtime_error);
  EXPECT_THROW(json::parse("01"), std::runtime_error);
  EXPECT_THROW(json::parse("\"tab\tinside\""), std::runtime_error);
  EXPECT_THROW(json::parse(std::string(100, '[')), std::runtime_error);
}

TEST(Json, WritesNonFiniteNumbersAsNull) {
  EXPECT_EQ(json::number(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(json::number(0.25), "0.25");
  EXPECT_EQ(json::number(480), "480");
}

}  // namespace
}  // namespace gamecam::render
