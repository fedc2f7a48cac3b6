// Tests of base/json_input.h: valid JSON reads as nlohmann's parser reads it; duplicate keys,
// deep nesting and broken text are refused with a printable one-line reason; json_to converts
// only what fits, refusing the rest with the file and key named.
#include "cac/base/json_input.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac {
namespace {

std::string reason_of(const std::string& text) {
  try {
    parse_json_input(text);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(JsonInput, ReadsValidJsonAsTheParserDoes) {
  const std::string text = R"({"a": [1, 2, {"b": null}], "c": {"a": 1.5}, "d": "x"})";
  EXPECT_EQ(parse_json_input(text), nlohmann::json::parse(text));
  // The same key in different objects is no duplicate.
  EXPECT_EQ(parse_json_input(R"([{"k": 1}, {"k": 2}])").size(), 2U);
}

TEST(JsonInput, RefusesDuplicateKeysAtAnyDepth) {
  EXPECT_EQ(reason_of(R"({"dt": 0.01, "dt": 0.02})"), "duplicate key 'dt'");
  EXPECT_EQ(reason_of(R"({"a": {"b": 1, "c": [], "b": 2}})"), "duplicate key 'b'");
}

TEST(JsonInput, RefusesNestingPastTheLimit) {
  const std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_NO_THROW(parse_json_input(ok));
  const std::string deep(1'000'000, '[');
  EXPECT_EQ(reason_of(deep), "nested deeper than 64 levels");
}

TEST(JsonInput, BrokenTextGivesOnePrintableLine) {
  for (const std::string& text :
       {std::string(), std::string("{\"a\": "), std::string("\x01\xff\x00", 3),
        "\"" + std::string(100000, 'z'), std::string("[1e999]")}) {
    const std::string why = reason_of(text);
    EXPECT_NE(why, "accepted");
    EXPECT_LE(why.size(), 200U) << why;
    for (const char c : why) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << why;
  }
}

// json_to's refusal of `j` as T, or "accepted".
template <class T, class... Bounds>
std::string refusal(const nlohmann::json& j, Bounds... bounds) {
  try {
    (void)json_to<T>(j, "f.json: key k", bounds...);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "accepted";
}

// The fuzz finding: 4.4e123 cast to int is undefined behaviour; it is refused before the cast.
TEST(JsonTo, RefusesANumberOutOfRangeBeforeConvertingIt) {
  const nlohmann::json huge = parse_json_input("4.4e123");
  EXPECT_EQ(refusal<int>(huge, 1, std::numeric_limits<int>::max()),
            "f.json: key k: 4.4e+123 is out of range for an integer (1 .. 2147483647)");
  EXPECT_EQ(refusal<int>(huge),
            "f.json: key k: 4.4e+123 is out of range for an integer (-2147483648 .. 2147483647)");
  EXPECT_NE(refusal<std::int64_t>(huge).find("out of range"), std::string::npos);
  EXPECT_NE(refusal<std::uint64_t>(huge).find("out of range"), std::string::npos);
  EXPECT_NE(refusal<std::uint64_t>(parse_json_input("-4.4e123")).find("out of range"),
            std::string::npos);
}

// JSON integers that do not fit are refused, never wrapped (2^32 + 1 would read as int 1).
TEST(JsonTo, RefusesAnIntegerThatDoesNotFitTheType) {
  EXPECT_EQ(refusal<int>(nlohmann::json(4294967297LL)),
            "f.json: key k: 4294967297 is out of range for an integer (-2147483648 .. 2147483647)");
  EXPECT_EQ(refusal<int>(nlohmann::json(1000000000000000LL)),
            "f.json: key k: 1000000000000000 is out of range for an integer (-2147483648 .. "
            "2147483647)");
  const nlohmann::json max_u64 = parse_json_input("18446744073709551615");
  EXPECT_EQ(json_to<std::uint64_t>(max_u64, "w"), std::numeric_limits<std::uint64_t>::max());
  EXPECT_NE(refusal<std::int64_t>(max_u64).find("out of range"), std::string::npos);
  EXPECT_NE(refusal<long long>(max_u64).find("out of range"), std::string::npos);
  EXPECT_EQ(refusal<std::uint64_t>(nlohmann::json(-1)),
            "f.json: key k: -1 is out of range for an integer (0 .. 18446744073709551615)");
  // Bounds are inclusive.
  EXPECT_EQ(json_to<int>(nlohmann::json(1), "w", 1, 5), 1);
  EXPECT_EQ(json_to<int>(nlohmann::json(5), "w", 1, 5), 5);
  EXPECT_EQ(refusal<int>(nlohmann::json(0), 1, 5),
            "f.json: key k: 0 is out of range for an integer (1 .. 5)");
  EXPECT_EQ(json_to<std::int64_t>(nlohmann::json(std::numeric_limits<std::int64_t>::min()), "w"),
            std::numeric_limits<std::int64_t>::min());
}

// A number with no fraction is an integer however it is written; 2^63 and 2^64 are the first
// doubles past the 64-bit ranges (the ranges' ends are not doubles).
// A tree built in memory holds a non-negative int as a signed JSON integer: still an unsigned.
TEST(JsonTo, ASignedNonNegativeIntegerIsAnUnsigned) {
  EXPECT_EQ(json_to<std::uint64_t>(nlohmann::json(11), "w"), 11U);
  EXPECT_THROW(json_to<std::uint64_t>(nlohmann::json(-1), "w"), UsageError);
}

TEST(JsonTo, TakesIntegralNumbersAndRefusesFractions) {
  EXPECT_EQ(json_to<int>(parse_json_input("1e5"), "w"), 100000);
  EXPECT_EQ(json_to<int>(parse_json_input("-3.0"), "w"), -3);
  EXPECT_EQ(refusal<int>(parse_json_input("1.5")), "f.json: key k: 1.5 is not an integer");
  EXPECT_NE(refusal<std::int64_t>(parse_json_input("9223372036854775808.0")).find("out of range"),
            std::string::npos);
  EXPECT_EQ(json_to<std::int64_t>(parse_json_input("-9223372036854775808.0"), "w"),
            std::numeric_limits<std::int64_t>::min());
  EXPECT_NE(refusal<std::uint64_t>(parse_json_input("18446744073709551616.0")).find("out of range"),
            std::string::npos);
  EXPECT_EQ(json_to<std::uint64_t>(parse_json_input("9223372036854775808.0"), "w"),
            std::uint64_t{1} << 63U);
}

TEST(JsonTo, RefusesTheWrongTypeNamingTheExpectedOne) {
  EXPECT_EQ(refusal<int>(nlohmann::json("3")), "f.json: key k: expected an integer, got \"3\"");
  EXPECT_EQ(refusal<double>(nlohmann::json(true)), "f.json: key k: expected a number, got true");
  EXPECT_EQ(refusal<bool>(nlohmann::json(1)), "f.json: key k: expected true or false, got 1");
  EXPECT_EQ(refusal<std::string>(nlohmann::json(nullptr)),
            "f.json: key k: expected a string, got null");
  // A tree built in memory (not parsed) may hold what JSON text cannot.
  EXPECT_EQ(refusal<double>(nlohmann::json(std::numeric_limits<double>::infinity())),
            "f.json: key k: inf is not finite");
  // The value is quoted as an excerpt: one short printable line.
  const std::string why = refusal<int>(nlohmann::json(std::string(1000, '\x01')));
  EXPECT_LE(why.size(), 200U);
}

TEST(JsonTo, ReadsEveryTypeItNames) {
  EXPECT_EQ(json_to<double>(parse_json_input("0.1"), "w"), 0.1);
  EXPECT_EQ(json_to<double>(parse_json_input("18446744073709551615"), "w"), 18446744073709551615.0);
  EXPECT_TRUE(json_to<bool>(nlohmann::json(true), "w"));
  EXPECT_EQ(json_to<std::string>(nlohmann::json("x"), "w"), "x");
  EXPECT_EQ(json_to<std::vector<double>>(parse_json_input("[0.02, 1]"), "w"),
            (std::vector<double>{0.02, 1.0}));
}

// A list names the bad element.
TEST(JsonTo, ListsNameTheBadElement) {
  EXPECT_EQ(refusal<std::vector<double>>(parse_json_input("[0.02, \"x\"]")),
            "f.json: key k[1]: expected a number, got \"x\"");
  EXPECT_EQ(refusal<std::vector<std::string>>(parse_json_input("\"cac\"")),
            "f.json: key k: expected an array, got \"cac\"");
}

// The one reader of JSON input files: every refusal names the file.
TEST(ReadJsonObject, RefusalsNameTheFile) {
  const std::filesystem::path f =
      std::filesystem::temp_directory_path() / "cac_read_json_object_test.json";
  const auto refused = [&](const std::string& text) {
    std::ofstream(f) << text;
    try {
      (void)read_json_object(f, "a thing");
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused(R"({"a": 1})"), "accepted");
  EXPECT_EQ(refused("[1]"), f.string() + ": expected a JSON object (a thing), got an array");
  EXPECT_EQ(refused("3"), f.string() + ": expected a JSON object (a thing), got a number");
  EXPECT_EQ(refused("null"), f.string() + ": expected a JSON object (a thing), got null");
  EXPECT_EQ(refused(R"({"a": 1, "a": 2})"), f.string() + ": not valid JSON: duplicate key 'a'");
  EXPECT_EQ(refused("{").find(f.string() + ": not valid JSON: "), 0U);
  std::filesystem::remove(f);
  EXPECT_NE(refused("").find("not valid JSON"), std::string::npos);
  std::filesystem::remove(f);
  try {
    (void)read_json_object(f, "a thing");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
  }
}
}  // namespace
}  // namespace cac
