// ts/json.h: parsing through nlohmann-json with every error a Status naming the file, the line and
// the column, the places of values, the limits; JsonErrorAt's and LocateJson's counting.
#include "ts/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>
#include <string_view>

namespace ts {
namespace {

JsonDocument Parse(std::string_view text) {
  Result<JsonDocument> document = ParseJson(text, "t.json");
  EXPECT_TRUE(document.ok()) << document.status().ToString();
  return document.ok() ? std::move(document).value() : JsonDocument();
}

Status ErrorOf(std::string_view text, const JsonLimits& limits = {}) {
  return ParseJson(text, "t.json", limits).status();
}

// The status failed, its message holds each of `parts` and is one line.
::testing::AssertionResult Mentions(const Status& status, std::initializer_list<std::string_view> parts) {
  if (status.ok()) return ::testing::AssertionFailure() << "no error";
  if (status.message().find('\n') != std::string::npos) return ::testing::AssertionFailure() << status.message();
  for (std::string_view part : parts)
    if (status.message().find(part) == std::string::npos)
      return ::testing::AssertionFailure() << "'" << status.message() << "' does not mention '" << part << "'";
  return ::testing::AssertionSuccess();
}

TEST(JsonTest, ParsesScalars) {
  EXPECT_TRUE(Parse("null").root().is_null());
  EXPECT_TRUE(Parse(" true ").root().get<bool>());
  EXPECT_FALSE(Parse("false").root().get<bool>());
  EXPECT_EQ(Parse("\"hi\"").root().get<std::string>(), "hi");
  EXPECT_EQ(Parse("\t\r\n 42 \n").root().get<double>(), 42.0);
}

TEST(JsonTest, ParsesNumbersInJsonGrammar) {
  const double minus_zero = Parse("-0").root().get<double>();
  EXPECT_EQ(minus_zero, 0.0);
  EXPECT_TRUE(std::signbit(minus_zero));
  EXPECT_EQ(Parse("1e-3").root().get<double>(), 1e-3);
  EXPECT_EQ(Parse("-12.5E+2").root().get<double>(), -1250.0);
  EXPECT_EQ(Parse("0.1").root().get<double>(), 0.1);
  EXPECT_EQ(Parse("1.7976931348623157e308").root().get<double>(), 1.7976931348623157e308);
  EXPECT_EQ(Parse("4.9e-324").root().get<double>(), 4.9e-324);
  EXPECT_EQ(Parse("-9223372036854775808").root().get<double>(), -9223372036854775808.0);
  EXPECT_EQ(Parse("18446744073709551616").root().get<double>(), 18446744073709551616.0);  // past 64 bits
}

TEST(JsonTest, RejectsNumbersOutsideJsonGrammar) {
  for (const char* bad : {"01", "-01", "1.", ".5", "+1", "1e", "1e+", "-", "0x10", "1.e5", "--1", "1-2", "Infinity",
                          "-Infinity", "NaN", "1_000"}) {
    const Status status = ErrorOf(bad);
    EXPECT_EQ(status.code(), StatusCode::kInvalidArgument) << bad;
    EXPECT_TRUE(Mentions(status, {"t.json:1:", "syntax error"})) << bad;
  }
  EXPECT_TRUE(Mentions(ErrorOf("1."), {"t.json:1:1:", "invalid number; expected digit after '.'"}));
  EXPECT_TRUE(Mentions(ErrorOf("01"), {"t.json:1:2:", "unexpected number literal"}));  // where the second starts
}

TEST(JsonTest, RejectsNumbersBeyondDoubleRange) {
  EXPECT_TRUE(Mentions(ErrorOf("[1e400]"), {"t.json:1:2:", "'1e400'", "out of the range"}));
  EXPECT_TRUE(Mentions(ErrorOf("[0,\n -1e-400]"), {"t.json:2:2:", "'-1e-400'", "out of the range"}));
  const Status long_one = ErrorOf("[1e" + std::string(1000, '9') + "]");
  EXPECT_TRUE(Mentions(long_one, {"t.json:1:2:", "'1e999", "...'", "out of the range"}));
  EXPECT_LT(long_one.message().size(), 200u);
}

TEST(JsonTest, KeepsMembersInFileOrder) {
  const JsonDocument document = Parse(R"({"b": [1, [2, {"c": null}], []], "a": {}})");
  const Json& v = document.root();
  ASSERT_TRUE(v.is_object());
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v.begin().key(), "b");
  EXPECT_EQ(std::next(v.begin()).key(), "a");
  const Json& b = v["b"];
  ASSERT_EQ(b.size(), 3u);
  EXPECT_TRUE(b[1][1]["c"].is_null());
  EXPECT_TRUE(b[2].empty());
  EXPECT_TRUE(v["a"].empty());
  EXPECT_FALSE(v.contains("z"));
}

TEST(JsonTest, RecordsWhereEachValueAndKeyStarts) {
  const std::string text = "{\n  \"k\": [1,\n   true],\n \"s\" : \"x\"}";
  const JsonDocument document = Parse(text);
  const Json& root = document.root();
  EXPECT_EQ(document.offset(root), 0u);
  const JsonLocation t = LocateJson(text, document.offset(root["k"][1]));
  EXPECT_EQ(t.line, 3u);
  EXPECT_EQ(t.column, 4u);
  EXPECT_EQ(document.offset(root["k"]), text.find('['));
  EXPECT_EQ(document.key_offset(root["k"]), text.find("\"k\""));
  EXPECT_EQ(document.offset(root["k"][0]), text.find('1'));
  EXPECT_EQ(document.key_offset(root["k"][0]), text.find('1'));  // an element has no key
  EXPECT_EQ(document.offset(root["s"]), text.find("\"x\""));
  EXPECT_EQ(document.key_offset(root["s"]), text.find("\"s\""));
}

TEST(JsonTest, PlacesSurviveAMove) {
  const std::string text = "[0, [10, 20]]";
  Result<JsonDocument> parsed = ParseJson(text, "t.json");
  ASSERT_TRUE(parsed.ok());
  const JsonDocument document = std::move(parsed).value();
  EXPECT_EQ(document.offset(document.root()), 0u);
  EXPECT_EQ(document.offset(document.root()[1][1]), text.find("20"));
}

TEST(JsonTest, DecodesEveryEscape) {
  EXPECT_EQ(Parse(R"("\" \\ \/ \b \f \n \r \t")").root(), "\" \\ / \b \f \n \r \t");
  EXPECT_EQ(Parse(R"("\u0041\u00e9\u20AC")").root(), "A\xC3\xA9\xE2\x82\xAC");
  EXPECT_EQ(Parse(R"("\ud83d\ude00")").root(), "\xF0\x9F\x98\x80");
  EXPECT_EQ(Parse(R"("a\u0000b")").root(), std::string("a\0b", 3));
  EXPECT_EQ(Parse("\"\xC3\xA9\xF0\x9F\x98\x80\"").root(), "\xC3\xA9\xF0\x9F\x98\x80");
}

TEST(JsonTest, NamesTheByteWhereAStringGoesWrong) {
  EXPECT_TRUE(Mentions(ErrorOf(R"("a\x")"), {"t.json:1:4:", "forbidden character after backslash"}));
  EXPECT_TRUE(Mentions(ErrorOf(R"("\u12G4")"), {"4 hex digits"}));
  EXPECT_TRUE(Mentions(ErrorOf(R"("\ud83d")"), {"surrogate"}));
  EXPECT_TRUE(Mentions(ErrorOf(R"("\ud83d\u0041")"), {"surrogate"}));
  EXPECT_TRUE(Mentions(ErrorOf(R"("\ude00")"), {"surrogate"}));
  EXPECT_TRUE(Mentions(ErrorOf("\"a\nb\""), {"t.json:1:3:", "control character U+000A"}));
  for (const char* bad : {"\"\xC3\"", "\"\xC0\xAF\"", "\"\xED\xA0\x80\"", "\"\xF4\x90\x80\x80\"", "\"\xFF\""})
    EXPECT_TRUE(Mentions(ErrorOf(bad), {"t.json:1:", "ill-formed UTF-8"})) << bad;
}

TEST(JsonTest, NamesTheStartOfAStringNeverClosedAndQuotesLittleOfIt) {
  const Status status = ErrorOf("[\"" + std::string(10'000, 'a'));
  EXPECT_TRUE(Mentions(status, {"t.json:1:2:", "missing closing quote", "aaa..."}));
  EXPECT_LT(status.message().size(), 200u);
}

TEST(JsonTest, NamesTheTokenWhereTheSyntaxFails) {
  EXPECT_TRUE(Mentions(ErrorOf("tru"), {"t.json:1:1:", "invalid literal", "'tru'"}));
  EXPECT_TRUE(Mentions(ErrorOf("'a'"), {"t.json:1:1:", "invalid literal"}));
  EXPECT_TRUE(Mentions(ErrorOf("[nullx]"), {"t.json:1:6:", "invalid literal"}));
  EXPECT_TRUE(Mentions(ErrorOf("[1 2]"), {"t.json:1:4:", "unexpected number literal; expected ']'"}));
  EXPECT_TRUE(Mentions(ErrorOf("{\"a\" 1}"), {"t.json:1:6:", "expected ':'"}));
  EXPECT_TRUE(Mentions(ErrorOf("{a: 1}"), {"t.json:1:2:", "expected string literal"}));
  EXPECT_TRUE(Mentions(ErrorOf("[,1]"), {"t.json:1:2:", "unexpected ','"}));
  EXPECT_TRUE(Mentions(ErrorOf("{\"a\"::1}"), {"t.json:1:6:", "unexpected ':'"}));
  EXPECT_TRUE(Mentions(ErrorOf("[1] // note"), {"t.json:1:5:", "expected end of input"}));
}

TEST(JsonTest, CallsATrailingCommaByItsName) {
  EXPECT_TRUE(Mentions(ErrorOf("[1, 2,]"), {"t.json:1:7: trailing comma before ']'"}));
  EXPECT_TRUE(Mentions(ErrorOf("[\"a\" ,\n ]"), {"t.json:2:2: trailing comma before ']'"}));
  EXPECT_TRUE(Mentions(ErrorOf("{\"a\": 1,}"), {"t.json:1:9: trailing comma before '}'"}));
}

TEST(JsonTest, RejectsTrailingGarbage) {
  EXPECT_TRUE(Mentions(ErrorOf("{} {}"), {"t.json:1:4:", "expected end of input"}));
  EXPECT_TRUE(Mentions(ErrorOf("1\n\n x"), {"t.json:3:2:"}));
}

TEST(JsonTest, RejectsEmptyAndTruncatedInput) {
  EXPECT_TRUE(Mentions(ErrorOf(""), {"t.json:1:1:", "unexpected end of input"}));
  EXPECT_TRUE(Mentions(ErrorOf(" \n "), {"t.json:2:2:", "unexpected end of input"}));
  EXPECT_TRUE(Mentions(ErrorOf("[1,\n[2"), {"t.json:2:3:", "unexpected end of input; expected ']'"}));
  EXPECT_TRUE(Mentions(ErrorOf("{\"a\":"), {"t.json:1:5:", "unexpected end of input"}));
  EXPECT_TRUE(Mentions(ErrorOf("{\"a\""), {"t.json:1:5:", "expected ':'"}));
}

TEST(JsonTest, AcceptsAByteOrderMark) {
  const std::string text = "\xEF\xBB\xBF [7]";
  const JsonDocument document = Parse(text);
  EXPECT_EQ(document.root()[0], 7);
  EXPECT_EQ(document.offset(document.root()), 4u);
  EXPECT_EQ(document.offset(document.root()[0]), 5u);
}

TEST(JsonTest, RejectsDuplicateKeys) {
  EXPECT_TRUE(Mentions(ErrorOf(R"({"a": 1, "b": 2, "a": 3})"), {"t.json:1:18:", "duplicate key 'a'"}));
  std::string many = "{";
  for (int i = 0; i < 100; ++i) many += "\"k" + std::to_string(i) + "\": 0, ";
  many += "\"k7\": 1}";
  EXPECT_TRUE(Mentions(ErrorOf(many), {"duplicate key 'k7'"}));
  EXPECT_TRUE(ParseJson(R"({"a": {"a": 1}, "b": [{"a": 2}, {"a": 3}]})", "t.json").ok());  // each object its own
}

TEST(JsonTest, EnforcesDepthLimit) {
  const std::string ok = std::string(64, '[') + std::string(64, ']');
  EXPECT_TRUE(ParseJson(ok, "t.json").ok());
  const std::string deep = std::string(65, '[') + std::string(65, ']');
  const Status status = ErrorOf(deep);
  EXPECT_EQ(status.code(), StatusCode::kResourceExhausted);
  EXPECT_TRUE(Mentions(status, {"t.json:1:65:", "deeper than 64"}));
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
  EXPECT_TRUE(Mentions(status, {"t.json:1:8:", "more than 3 values"}));
}

TEST(JsonTest, CountsColumnsInCharactersAndLinesAcrossLineEnds) {
  EXPECT_TRUE(Mentions(ErrorOf("[\"\xC3\xA9\xC3\xA9\", x]"), {"t.json:1:8:"}));
  EXPECT_TRUE(Mentions(ErrorOf("[1,\r\n2,\r3 x]"), {"t.json:3:3:"}));
}

TEST(JsonTest, NamesNoFileWhenGivenNone) {
  EXPECT_EQ(ParseJson("[", "").status().message().rfind("1:2: ", 0), 0u) << ParseJson("[", "").status().message();
  EXPECT_EQ(JsonErrorAt(StatusCode::kInvalidArgument, "", "ab\ncd", 4, "bad").message(), "2:2: bad");
  EXPECT_EQ(JsonErrorAt(StatusCode::kInvalidArgument, "f.json", "ab\ncd", 4, "bad").message(), "f.json:2:2: bad");
}

TEST(JsonTest, NamesEachTypeForMessages) {
  EXPECT_EQ(JsonTypeName(Json()), "null");
  EXPECT_EQ(JsonTypeName(Json(true)), "a boolean");
  EXPECT_EQ(JsonTypeName(Json(1)), "a number");
  EXPECT_EQ(JsonTypeName(Json(1.5)), "a number");
  EXPECT_EQ(JsonTypeName(Json("s")), "a string");
  EXPECT_EQ(JsonTypeName(Json::array()), "an array");
  EXPECT_EQ(JsonTypeName(Json::object()), "an object");
}

}  // namespace
}  // namespace ts
