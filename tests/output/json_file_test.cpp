// Tests of json_file.h: nlohmann-json with FILE:LINE:COLUMN errors, the files' layout and
// fixed-decimal numbers.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include <gamecam/render/json_file.h>

namespace gamecam::render {
namespace {

// The error parseJson gives for `text`; fails the test when it parses.
JsonError errorOf(const std::string& text) {
  try {
    parseJson(text, "f.json");
  } catch (const JsonError& e) {
    return e;
  }
  ADD_FAILURE() << "parsed: " << text;
  return JsonError("", 0, 0, "");
}

TEST(JsonFile, CountsLinesAndColumnsFromOne) {
  const std::string text = "ab\ncd\n\nx";
  EXPECT_EQ(positionOf(text, 0).line, 1);
  EXPECT_EQ(positionOf(text, 0).column, 1);
  EXPECT_EQ(positionOf(text, 1).column, 2);
  EXPECT_EQ(positionOf(text, 2).column, 3);  // the '\n' itself ends line 1
  EXPECT_EQ(positionOf(text, 3).line, 2);
  EXPECT_EQ(positionOf(text, 3).column, 1);
  EXPECT_EQ(positionOf(text, 6).line, 3);
  EXPECT_EQ(positionOf(text, 7).line, 4);
  EXPECT_EQ(positionOf(text, 99).line, 4);  // past the end: after the last byte
  EXPECT_EQ(positionOf(text, 99).column, 2);
  EXPECT_EQ(positionOf("", 5).column, 1);
}

TEST(JsonFile, NamesTheFileLineAndColumnOfAnError) {
  const JsonError e = errorOf("{\n  \"a\": 1,\n  \"b\" 2\n}");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 7);  // the 2 where ':' belongs
  const std::string what = e.what();
  EXPECT_EQ(what.rfind("f.json:3:7: error: ", 0), 0u) << what;
  EXPECT_NE(what.find("expected ':'"), std::string::npos) << what;
  EXPECT_EQ(what.find("json.exception"), std::string::npos) << "nlohmann's prefix is dropped";
}

TEST(JsonFile, PlacesErrorsOnLaterLinesAndAtTheEnd) {
  JsonError e = errorOf("[1,\n 2,\n 3,,]");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 4);  // the second comma
  e = errorOf("{\"format\": \"x\", ");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 17);  // just after the last byte: the text ended too soon
  e = errorOf("{\"a\": 1} x");
  EXPECT_EQ(e.column(), 10);
  e = errorOf("\"tab\tinside\"");
  EXPECT_EQ(e.column(), 5);
  e = errorOf("\xef\xbb\xbf\n  nope");
  EXPECT_EQ(e.line(), 2);
}

TEST(JsonFile, RefusesWhatRfc8259Refuses) {
  for (const char* text :
       {"01", "[1, 2", "{\"a\": 1,}", "// c\n{}", "'a'", "\"\xff\"", "", "nan"}) {
    EXPECT_THROW(parseJson(text, "f.json"), JsonError) << text;
  }
}

TEST(JsonFile, ReadsBackWhatItWrites) {
  const Json j = {{"s", "x\"\\\ty\n\x01"},
                  {"n", 0.0020833333333333333},
                  {"a", {1, -2.5e3, true, nullptr}},
                  {"u", "Grüße \xF0\x9F\x98\x80"}};
  const std::string text = jsonText(j);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find("\"s\": \"x\\\"\\\\\\ty\\n\\u0001\""), std::string::npos) << text;
  EXPECT_NE(text.find("Grüße"), std::string::npos) << "UTF-8 is kept, not escaped";
  const Json back = parseJson(text, "f.json");
  EXPECT_EQ(back, j);
  EXPECT_EQ(back["n"].get<double>(), 0.0020833333333333333);
  EXPECT_EQ(parseJson("\"\\u00fc\\ud83d\\ude00\"", "f").get<std::string>(), "ü\xF0\x9F\x98\x80");
}

TEST(JsonFile, KeepsMembersInTheOrderWritten) {
  Json j;
  j["zeta"] = 1;
  j["alpha"] = 2;
  EXPECT_EQ(jsonText(j), "{\n  \"zeta\": 1,\n  \"alpha\": 2\n}\n");
  EXPECT_EQ(parseJson(jsonText(j), "f").begin().key(), "zeta");
}

TEST(JsonFile, ReplacesBytesThatAreNotUtf8) {
  const std::string text =
      jsonText(Json("a\xff"
                    "b"));
  EXPECT_EQ(text,
            "\"a\xEF\xBF\xBD"
            "b\"\n");
}

TEST(JsonFile, WritesFixedDecimals) {
  EXPECT_EQ(fixedDecimals(0.125, 2).dump(), "0.12");  // printf's rounding (to even here)
  EXPECT_EQ(fixedDecimals(2.0 / 3.0, 4).dump(), "0.6667");
  EXPECT_EQ(fixedDecimals(60.0, 4).dump(), "60.0");
  EXPECT_EQ(fixedDecimals(1234.4999, 0).dump(), "1234");
  EXPECT_TRUE(fixedDecimals(7.0, 0).is_number_integer());
  EXPECT_EQ(fixedDecimals(std::numeric_limits<double>::infinity(), 2).dump(), "null");
  EXPECT_EQ(fixedDecimals(std::numeric_limits<double>::quiet_NaN(), 0).dump(), "null");
  EXPECT_EQ(fixedDecimals(1e300, 0).get<double>(), 1e300);
}

TEST(JsonFile, MemberOfIsNullWhenAbsent) {
  const Json j = {{"a", {{"b", 1}}}};
  EXPECT_EQ(memberOf(memberOf(j, "a"), "b"), 1);
  EXPECT_TRUE(memberOf(j, "missing").is_null());
  EXPECT_TRUE(memberOf(memberOf(j, "missing"), "deeper").is_null());
  EXPECT_TRUE(memberOf(Json(3), "a").is_null());
}

TEST(JsonFile, ReadsAFileAndNamesItInTheError) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gamecam_json_file";
  std::filesystem::create_directories(dir);
  const std::string good = (dir / "good.json").string(), bad = (dir / "bad.json").string();
  std::ofstream(good) << "{\"a\": [1, 2]}\n";
  std::ofstream(bad) << "{\n\"a\": [1, 2}\n";
  EXPECT_EQ(readJsonFile(good)["a"][1], 2);
  try {
    readJsonFile(bad);
    FAIL() << "parsed";
  } catch (const JsonError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(bad + ":2:11: error: ", 0), 0u) << e.what();
  }
  EXPECT_THROW(readJsonFile((dir / "none.json").string()), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gamecam::render

namespace gamecam::render {
namespace {
// A number beyond a double's range (found by fuzz_failure_json) is a JsonError with a position,
// not nlohmann's out_of_range escaping to the caller.
TEST(JsonFile, ANumberTooLargeForADoubleIsAJsonError) {
  EXPECT_THROW(parseJson("999E9992", "big.json"), JsonError);
}
}  // namespace
}  // namespace gamecam::render
