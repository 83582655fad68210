#include "json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_files.h"

namespace ts::import {
namespace {

using testing::ErrorMentions;

JsonValue Parse(std::string_view text) {
  Result<JsonValue> value = ParseJson(text, "t.json");
  EXPECT_TRUE(value.ok()) << value.status().ToString();
  return value.ok() ? *value : JsonValue();
}

Status ErrorOf(std::string_view text, const JsonLimits& limits = {}) { return ParseJson(text, "t.json", limits).status(); }

TEST(JsonTest, ParsesScalars) {
  EXPECT_EQ(Parse("null").type(), JsonType::kNull);
  EXPECT_TRUE(Parse(" true ").boolean());
  EXPECT_FALSE(Parse("false").boolean());
  EXPECT_EQ(Parse("\"hi\"").string(), "hi");
  EXPECT_EQ(Parse("\t\r\n 42 \n").number(), 42.0);
}

TEST(JsonTest, ParsesNumbersInJsonGrammar) {
  const double minus_zero = Parse("-0").number();
  EXPECT_EQ(minus_zero, 0.0);
  EXPECT_TRUE(std::signbit(minus_zero));
  EXPECT_EQ(Parse("1e-3").number(), 1e-3);
  EXPECT_EQ(Parse("-12.5E+2").number(), -1250.0);
  EXPECT_EQ(Parse("0.1").number(), 0.1);
  EXPECT_EQ(Parse("1.7976931348623157e308").number(), 1.7976931348623157e308);
  EXPECT_EQ(Parse("4.9e-324").number(), 4.9e-324);
}

TEST(JsonTest, RejectsNumbersOutsideJsonGrammar) {
  for (const char* bad : {"01", "-01", "1.", ".5", "+1", "1e", "1e+", "-", "0x10", "1.e5", "--1", "1-2", "Infinity",
                          "-Infinity", "NaN", "1_000"})
    EXPECT_TRUE(ErrorMentions(ErrorOf(bad), {"t.json:1:1: invalid"})) << bad;
}

TEST(JsonTest, RejectsNumbersBeyondDoubleRange) {
  EXPECT_TRUE(ErrorMentions(ErrorOf("[1e400]"), {"t.json:1:2:", "'1e400'", "out of the range"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("-1e-400"), {"out of the range"}));
}

TEST(JsonTest, ParsesNestedContainersInOrder) {
  const JsonValue v = Parse(R"({"b": [1, [2, {"c": null}], []], "a": {}})");
  ASSERT_EQ(v.type(), JsonType::kObject);
  ASSERT_EQ(v.object().size(), 2u);
  EXPECT_EQ(v.object()[0].key, "b");
  EXPECT_EQ(v.object()[1].key, "a");
  const JsonValue& b = *v.Find("b");
  ASSERT_EQ(b.array().size(), 3u);
  EXPECT_EQ(b.array()[1].array()[1].Find("c")->type(), JsonType::kNull);
  EXPECT_TRUE(b.array()[2].array().empty());
  EXPECT_TRUE(v.Find("a")->object().empty());
  EXPECT_EQ(v.Find("z"), nullptr);
  EXPECT_EQ(b.Find("b"), nullptr);
}

TEST(JsonTest, RecordsWhereEachValueStarts) {
  const std::string text = "{\n  \"k\": [1,\n   true]\n}";
  const JsonValue v = Parse(text);
  const JsonValue& t = v.Find("k")->array()[1];
  const JsonLocation at = LocateJson(text, t.offset());
  EXPECT_EQ(at.line, 3u);
  EXPECT_EQ(at.column, 4u);
}

TEST(JsonTest, DecodesEveryEscape) {
  EXPECT_EQ(Parse(R"("\" \\ \/ \b \f \n \r \t")").string(), "\" \\ / \b \f \n \r \t");
  EXPECT_EQ(Parse(R"("\u0041\u00e9\u20AC")").string(), "A\xC3\xA9\xE2\x82\xAC");
  EXPECT_EQ(Parse(R"("\ud83d\ude00")").string(), "\xF0\x9F\x98\x80");
  EXPECT_EQ(Parse(R"("a\u0000b")").string(), std::string("a\0b", 3));
  EXPECT_EQ(Parse("\"\xC3\xA9\xF0\x9F\x98\x80\"").string(), "\xC3\xA9\xF0\x9F\x98\x80");
}

TEST(JsonTest, RejectsBadEscapes) {
  EXPECT_TRUE(ErrorMentions(ErrorOf(R"("a\x")"), {"t.json:1:3:", "invalid escape", "'x'"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf(R"("\u12G4")"), {"four hex digits"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf(R"("\u12")"), {"four hex digits"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf(R"("\ud83d")"), {"unpaired surrogate \\ud83d"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf(R"("\ud83dx")"), {"unpaired surrogate"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf(R"("\ud83d\u0041")"), {"unpaired surrogate"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf(R"("\ude00")"), {"unpaired surrogate \\ude00"}));
}

TEST(JsonTest, RejectsBadStrings) {
  EXPECT_TRUE(ErrorMentions(ErrorOf("\"abc"), {"t.json:1:1:", "never closed"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("\"a\nb\""), {"t.json:1:3:", "control character byte 0x0A"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("'a'"), {"expected a value, got '''"}));
  for (const char* bad : {"\"\xC3\"", "\"\xC0\xAF\"", "\"\xED\xA0\x80\"", "\"\xF4\x90\x80\x80\"", "\"\xFF\""})
    EXPECT_TRUE(ErrorMentions(ErrorOf(bad), {"t.json:1:2:", "invalid UTF-8"})) << bad;
}

TEST(JsonTest, RejectsBadTokens) {
  EXPECT_TRUE(ErrorMentions(ErrorOf("tru"), {"t.json:1:1:", "invalid token 'tru'"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("True"), {"invalid token 'True'"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("[nullx]"), {"t.json:1:2:", "invalid token 'nullx'"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("[1 2]"), {"t.json:1:4:", "expected ',' or ']'", "'2'"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("{\"a\" 1}"), {"t.json:1:6:", "expected ':' after the key 'a'"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("{a: 1}"), {"t.json:1:2:", "expected a string key, got 'a'"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("[1, 2,]"), {"t.json:1:7:", "trailing comma before ']'"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("{\"a\": 1,}"), {"t.json:1:9:", "trailing comma before '}'"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("[1] // note"), {"t.json:1:5:", "unexpected '/' after the JSON value"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("\xEF\xBB\xBF[]"), {"t.json:1:1:", "byte 0xEF"}));
}

TEST(JsonTest, RejectsTrailingGarbage) {
  EXPECT_TRUE(ErrorMentions(ErrorOf("{} {}"), {"t.json:1:4:", "after the JSON value"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("1\n\n x"), {"t.json:3:2:", "unexpected 'x'"}));
}

TEST(JsonTest, RejectsEmptyAndTruncatedInput) {
  EXPECT_TRUE(ErrorMentions(ErrorOf(" \n "), {"t.json:2:2:", "no JSON value"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("[1,\n[2"), {"t.json:2:3:", "inside the array opened at 2:1"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("{\"a\":"), {"expected a value, got the end of the input"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("{\"a\""), {"inside the object opened at 1:1"}));
}

TEST(JsonTest, RejectsDuplicateKeys) {
  EXPECT_TRUE(ErrorMentions(ErrorOf(R"({"a": 1, "b": 2, "a": 3})"), {"t.json:1:18:", "duplicate key 'a'"}));
  std::string many = "{";
  for (int i = 0; i < 100; ++i) many += "\"k" + std::to_string(i) + "\": 0, ";
  many += "\"k7\": 1}";
  EXPECT_TRUE(ErrorMentions(ErrorOf(many), {"duplicate key 'k7'"}));
}

TEST(JsonTest, EnforcesDepthLimit) {
  const std::string ok = std::string(64, '[') + std::string(64, ']');
  EXPECT_TRUE(ParseJson(ok, "t.json").ok());
  const std::string deep = std::string(65, '[') + std::string(65, ']');
  const Status status = ErrorOf(deep);
  EXPECT_EQ(status.code(), StatusCode::kResourceExhausted);
  EXPECT_TRUE(ErrorMentions(status, {"t.json:1:65:", "deeper than 64"}));
  // Far deeper than any stack would survive without the limit.
  EXPECT_EQ(ErrorOf(std::string(1'000'000, '[')).code(), StatusCode::kResourceExhausted);
}

TEST(JsonTest, EnforcesSizeAndValueLimits) {
  JsonLimits limits;
  limits.max_bytes = 8;
  EXPECT_EQ(ErrorOf("[1, 2, 3]", limits).code(), StatusCode::kResourceExhausted);
  EXPECT_TRUE(ParseJson("[1,2,3]", "t.json", limits).ok());
  limits = {};
  limits.max_values = 3;
  EXPECT_TRUE(ParseJson("[1, 2]", "t.json", limits).ok());
  const Status status = ErrorOf("[1, 2, 3]", limits);
  EXPECT_EQ(status.code(), StatusCode::kResourceExhausted);
  EXPECT_TRUE(ErrorMentions(status, {"t.json:1:8:", "more than 3 values"}));
}

TEST(JsonTest, CountsColumnsInCharactersAndLinesAcrossLineEnds) {
  EXPECT_TRUE(ErrorMentions(ErrorOf("[\"\xC3\xA9\xC3\xA9\", x]"), {"t.json:1:8:"}));
  EXPECT_TRUE(ErrorMentions(ErrorOf("[1,\r\n2,\r3 x]"), {"t.json:3:3:"}));
}

}  // namespace
}  // namespace ts::import
