// Tests of base/params.h on a local params struct: every field type, enums by name, nested
// keys, the errors that name the key, the nearest keys suggested for an unknown one, and
// range-checked numbers from config files.
#include "base/params.h"

#include <string>

#include <gtest/gtest.h>

namespace cac {
namespace {

enum class Shape { Round, Square };
constexpr auto enum_names(Shape) {
  return std::array{EnumName{Shape::Round, "round"}, EnumName{Shape::Square, "square"}};
}
constexpr std::string_view enum_noun(Shape) { return "shape"; }

// An enum with its own unknown-name message (a message older than the name table).
enum class Tone { Low, High };
constexpr auto enum_names(Tone) {
  return std::array{EnumName{Tone::Low, "low"}, EnumName{Tone::High, "high"}};
}
constexpr std::string_view enum_noun(Tone) { return "tone"; }
std::string enum_unknown_message(Tone, std::string_view what, std::string_view text) {
  return "no tone '" + std::string(text) + "' for " + std::string(what);
}

struct Inner {
  Shape shape = Shape::Round;
  int count = 3;
  template <class V>
  void visit(V& v) {
    v("shape", shape, "the shape");
    v("count", count, "how many");
  }
};

struct Outer {
  double rate = 0.5;
  bool on = false;
  std::string name = "a";
  std::uint64_t seed = 7;
  Inner inner;
  template <class V>
  void visit(V& v) {
    v("rate", rate, "a rate [1/s]");
    v("on", on, "a switch");
    v("name", name, "a name");
    v("seed", seed, "a seed");
    v.nested("inner", inner);
  }
};

TEST(Params, SetsEveryFieldTypeIncludingEnumsByName) {
  Outer o;
  apply_setting(o, "rate=0.25");
  apply_setting(o, "on=true");
  apply_setting(o, "name=b");
  apply_setting(o, "seed=18446744073709551615");
  apply_setting(o, "inner.shape=square");
  apply_setting(o, "inner.count=9");
  EXPECT_EQ(o.rate, 0.25);
  EXPECT_TRUE(o.on);
  EXPECT_EQ(o.name, "b");
  EXPECT_EQ(o.seed, 18446744073709551615ULL);
  EXPECT_EQ(o.inner.shape, Shape::Square);
  EXPECT_EQ(o.inner.count, 9);
}

TEST(Params, EnumErrorsNameKeyValueAndChoices) {
  Outer o;
  try {
    apply_setting(o, "inner.shape=oval");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "inner.shape: unknown shape 'oval' (expected round | square)");
  }
  nlohmann::json j = {{"inner", {{"shape", 3}}}};
  EXPECT_THROW(params_from_json(o, j), UsageError);
  j = {{"inner", {{"shape", "oval"}}}};
  EXPECT_THROW(params_from_json(o, j), UsageError);
}

TEST(Params, JsonRoundTripWritesEnumNames) {
  Outer o;
  o.inner.shape = Shape::Square;
  o.rate = 0.1;
  const nlohmann::json j = params_to_json(o);
  EXPECT_EQ(j["inner"]["shape"], "square");
  Outer back;
  params_from_json(back, j);
  EXPECT_EQ(back.inner.shape, Shape::Square);
  EXPECT_EQ(back.rate, 0.1);
  EXPECT_EQ(params_to_json(back), j);
}

// The refusal of `f`, or "accepted".
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Params, UnknownKeysAndBadValuesNameTheKey) {
  Outer o;
  const auto set = [&](const char* assignment) {
    return refusal([&] { apply_setting(o, assignment); });
  };
  const auto read = [&](const nlohmann::json& j) {
    return refusal([&] { params_from_json(o, j); });
  };
  EXPECT_EQ(set("nope=1"), "--set: unknown key 'nope'");
  EXPECT_EQ(set("rate"), "--set: expected KEY=VALUE, got 'rate'");
  EXPECT_EQ(set("rate=abc"), "--set rate: 'abc' is not a finite number");
  EXPECT_EQ(set("rate=nan"), "--set rate: 'nan' is not a finite number");
  EXPECT_EQ(set("on=maybe"), "--set on: 'maybe' is not a boolean (true|false)");
  EXPECT_EQ(set("inner.count=1.5"), "--set inner.count: '1.5' is not an integer");
  EXPECT_EQ(read({{"inner", {{"zzz", 1}}}}), "config: unknown key 'inner.zzz'");
  EXPECT_EQ(read({{"inner", 1}}), "config key inner: expected an object");
  EXPECT_EQ(read({{"rate", "fast"}}), "config key rate: expected a number, got \"fast\"");
  EXPECT_EQ(read({{"on", 1}}), "config key on: expected true or false, got 1");
}

// An unknown key is answered with the nearest known keys: a typo, a truncated name, a key
// under the wrong parent or without one (base/suggest.h).
TEST(Params, UnknownKeysSuggestTheNearestKnownOnes) {
  Outer o;
  EXPECT_EQ(refusal([&] { apply_setting(o, "inner.cont=2"); }),
            "--set: unknown key 'inner.cont' (did you mean inner.count?)");
  EXPECT_EQ(refusal([&] { apply_setting(o, "shape=round"); }),
            "--set: unknown key 'shape' (did you mean inner.shape?)");
  EXPECT_EQ(refusal([&] { apply_setting(o, "inner.rat=1"); }),
            "--set: unknown key 'inner.rat' (did you mean rate?)");
  // In a config file the suggestion covers the whole tree, not only the object the key is in.
  EXPECT_EQ(refusal([&] {
              params_from_json(o, {{"inner", {{"rate", 1.0}}}});
            }),
            "config: unknown key 'inner.rate' (did you mean rate?)");
  EXPECT_EQ(refusal([&] {
              params_from_json(o, {{"sead", 1}});
            }),
            "config: unknown key 'sead' (did you mean seed?)");
  EXPECT_EQ(o.seed, 7U);  // nothing read from a refused file's unknown key
}

// Every number of a config file goes through the checked reader: an integer key refuses a
// value out of its type's range instead of wrapping it (4294967297 would read as int 1).
TEST(Params, ConfigNumbersAreRangeCheckedBeforeConversion) {
  Outer o;
  const auto read = [&](const nlohmann::json& j) {
    return refusal([&] { params_from_json(o, j); });
  };
  EXPECT_EQ(read({{"inner", {{"count", 4294967297LL}}}}),
            "config key inner.count: 4294967297 is out of range for an integer (-2147483648 .. "
            "2147483647)");
  EXPECT_EQ(read({{"inner", {{"count", 1e30}}}}),
            "config key inner.count: 1e+30 is out of range for an integer (-2147483648 .. "
            "2147483647)");
  EXPECT_EQ(read({{"seed", -1}}),
            "config key seed: -1 is out of range for an integer (0 .. 18446744073709551615)");
  EXPECT_EQ(read({{"inner", {{"count", 2.5}}}}), "config key inner.count: 2.5 is not an integer");
  EXPECT_EQ(o.inner.count, 3);
  // A whole number written with an exponent is an integer.
  params_from_json(o, {{"inner", {{"count", 1e3}}}, {"seed", 18446744073709551615ULL}});
  EXPECT_EQ(o.inner.count, 1000);
  EXPECT_EQ(o.seed, 18446744073709551615ULL);
}

TEST(Params, KeyListIsDotted) {
  Outer o;
  const auto keys = param_keys(o);
  ASSERT_EQ(keys.size(), 6U);
  EXPECT_EQ(keys[4].first, "inner.shape");
}

TEST(EnumNames, RoundTripAndChoices) {
  EXPECT_EQ(enum_name(Shape::Square), "square");
  EXPECT_EQ(enum_from_name<Shape>("round"), Shape::Round);
  EXPECT_FALSE(enum_from_name<Shape>("Round").has_value());
  EXPECT_EQ(enum_choices<Shape>(), "round | square");
  EXPECT_EQ(parse_enum<Shape>("--shape", "square"), Shape::Square);
  EXPECT_THROW(parse_enum<Shape>("--shape", ""), UsageError);
}

TEST(EnumNames, AnEnumMaySupplyItsUnknownNameMessage) {
  EXPECT_EQ(parse_enum<Tone>("--tone", "high"), Tone::High);
  try {
    parse_enum<Tone>("--tone", "mid");
    FAIL() << "no exception";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "no tone 'mid' for --tone");
  }
}

}  // namespace
}  // namespace cac
