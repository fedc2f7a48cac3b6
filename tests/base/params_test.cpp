// Tests of base/params.h on a local params struct: every field type, enums by name, nested
// keys, the errors that name the key, the nearest keys suggested for an unknown one, and
// range-checked numbers from config files.
#include "cac/base/params.h"

#include <string>
#include <utility>
#include <vector>

#include "cac/base/part_list.h"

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

// Keys listed by a runtime list, not by a selector (the two-cue run's critic sections): the
// keys the readers remember (known_keys) follow what visit() lists.
struct Sections {
  std::vector<std::pair<std::string, Inner>> parts;
  template <class V>
  void visit(V& v) {
    for (auto& [name, part] : parts) v.nested(name, part);
  }
};

TEST(Params, RememberedKeysFollowWhatVisitLists) {
  Sections a{{{"x", Inner{}}}};
  Sections b{{{"y", Inner{}}}};
  EXPECT_EQ(params_detail::known_keys(a)->front().key, "x.shape");
  EXPECT_EQ(params_detail::known_keys(b)->front().key, "y.shape");
  apply_setting(b, "y.count=2");
  EXPECT_EQ(b.parts[0].second.count, 2);
  EXPECT_THROW(apply_setting(b, "x.count=2"), UsageError);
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

// ---- The tree of variants: choices of registered parts, rules, old names ----

struct CircleParams {
  double radius = 1.0;
  std::string color = "red";
  template <class V>
  void visit(V& v) {
    v("radius", radius, "radius [m]");
    v("color", color, "colour");
  }
  void validate(std::string_view prefix) const {
    if (!(radius > 0)) throw UsageError(std::string(prefix) + "radius: must be > 0");
  }
};

struct BoxParams {
  double width = 2.0;
  std::string color = "red";
  template <class V>
  void visit(V& v) {
    v("width", width, "width [m]");
    v("color", color, "colour");
  }
  void validate(std::string_view /*prefix*/) const {}
};

struct Part {
  std::string_view name;
  std::string_view summary;
  std::unique_ptr<ParamsBox> (*params)();
};

const PartList<Part>& shapes() {
  static const PartList<Part> list(
      "shape", {{"circle", "a round one", [] { return make_params_box<CircleParams>(); }},
                {"box", "a square one", [] { return make_params_box<BoxParams>(); }}});
  return list;
}

struct LiParams {
  int cells = 4;
  template <class V>
  void visit(V& v) {
    v("cells", cells, "cells [count]");
  }
  void validate(std::string_view /*prefix*/) const {}
};
struct LeadParams {
  int plates = 6;
  template <class V>
  void visit(V& v) {
    v("plates", plates, "plates [count]");
  }
  void validate(std::string_view /*prefix*/) const {}
};
const PartList<Part>& batteries() {
  static const PartList<Part> list(
      "battery", {{"li", "lithium", [] { return make_params_box<LiParams>(); }},
                  {"lead", "lead-acid", [] { return make_params_box<LeadParams>(); }}});
  return list;
}

struct GasParams {
  double octane = 95.0;
  template <class V>
  void visit(V& v) {
    v("octane", octane, "octane [1]");
  }
  void validate(std::string_view /*prefix*/) const {}
};
struct HybridParams {
  Choice battery{batteries(), "li"};
  template <class V>
  void visit(V& v) {
    v.choice("battery", battery, "the battery");
  }
  void validate(std::string_view prefix) const {
    battery.params().validate(std::string(prefix) + "battery.");
  }
};
const PartList<Part>& engines() {
  static const PartList<Part> list(
      "engine", {{"gas", "petrol", [] { return make_params_box<GasParams>(); }},
                 {"hybrid", "petrol and battery", [] { return make_params_box<HybridParams>(); }}});
  return list;
}

struct Scene {
  Choice shape{shapes(), "circle"};
  Choice engine{engines(), "gas"};
  Tone tone = Tone::Low;
  double hum = 1.0;     // low tone only
  double shriek = 2.0;  // high tone only
  template <class V>
  void visit(V& v) {
    v.alias("shape_kind", "shape.kind");
    v.alias("size", "shape.radius");
    v.retired("gamma", "derived from tau");
    v.choice("shape", shape, "what is drawn");
    v.choice_inline("engine", engine, "what drives it");
    v.rule("tone", tone, "the tone");
    if (tone == Tone::Low) {
      v("hum", hum, "hum [1]");
    } else {
      v("shriek", shriek, "shriek [1]");
    }
  }
};

std::vector<std::string> keys_of(const Scene& s) {
  std::vector<std::string> out;
  for (const auto& [key, doc] : param_keys(s)) out.push_back(key);
  return out;
}

TEST(ParamsTree, OnlyTheChosenAlternativesKeysExist) {
  Scene s;
  EXPECT_EQ(keys_of(s), (std::vector<std::string>{"shape.kind", "shape.radius", "shape.color",
                                                  "engine", "octane", "tone", "hum"}));
  apply_setting(s, "shape.kind=box");
  apply_setting(s, "engine=hybrid");
  apply_setting(s, "tone=high");
  EXPECT_EQ(keys_of(s),
            (std::vector<std::string>{"shape.kind", "shape.width", "shape.color", "engine",
                                      "battery.kind", "battery.cells", "tone", "shriek"}));
  const nlohmann::json j = params_to_json(s);
  EXPECT_EQ(j, nlohmann::json::parse(R"({"shape": {"kind": "box", "width": 2.0, "color": "red"},
      "engine": "hybrid", "battery": {"kind": "li", "cells": 4}, "tone": "high",
      "shriek": 2.0})"));
  Scene back;
  params_from_json(back, j);
  EXPECT_EQ(params_to_json(back), j);
  EXPECT_EQ(back.shape.name(), "box");
  EXPECT_EQ(back.engine.as<HybridParams>().battery.name(), "li");
}

TEST(ParamsTree, AKeyOfAnUnchosenAlternativeNamesItsOwner) {
  Scene s;
  const auto set = [&](const char* a) { return refusal([&] { apply_setting(s, a); }); };
  EXPECT_EQ(set("shape.width=3"),
            "--set: shape.width belongs to shape.kind=box; this run has kind=circle");
  EXPECT_EQ(set("shriek=1"), "--set: shriek belongs to tone=high; this run has tone=low");
  // Two choices away: the engine, then its battery.
  EXPECT_EQ(set("battery.plates=2"),
            "--set: battery.plates belongs to engine=hybrid, battery.kind=lead; this run has "
            "engine=gas");
  EXPECT_EQ(set("gamma=1"), "--set: gamma: no longer a key: derived from tau");
  EXPECT_EQ(set("shape.kind=oval"), "shape.kind: unknown shape 'oval' (expected circle | box)");
  EXPECT_EQ(set("shape.radus=3"), "--set: unknown key 'shape.radus' (did you mean shape.radius?)");
  EXPECT_EQ(refusal([&] {
              params_from_json(s, {{"shape", {{"width", 3}}}});
            }),
            "config: shape.width belongs to shape.kind=box; this run has kind=circle");
  EXPECT_EQ(params_to_json(s), params_to_json(Scene{}));  // nothing changed
}

// In one batch the selectors go first, so the order of the keys does not matter; a key of
// the alternative the batch leaves is refused (Strict) or dropped (Lenient).
TEST(ParamsTree, SelectorsComeFirstInABatch) {
  Scene s;
  apply_settings(s, {parse_assignment("battery.cells=7"), parse_assignment("engine=hybrid")});
  EXPECT_EQ(s.engine.as<HybridParams>().battery.as<LiParams>().cells, 7);
  Scene t;
  EXPECT_EQ(
      refusal([&] {
        apply_settings(t, {parse_assignment("shape.radius=3"), parse_assignment("shape.kind=box")});
      }),
      "--set: shape.radius belongs to shape.kind=circle; this run has kind=box");
  Scene u;
  apply_settings(u, {parse_assignment("shape.radius=3", Trust::Lenient),
                     parse_assignment("shape.kind=box", Trust::Lenient),
                     parse_assignment("shape.width=5", Trust::Lenient)});
  EXPECT_EQ(u.shape.as<BoxParams>().width, 5.0);
  // Lenient drops the keys of other alternatives, never a key that exists nowhere.
  EXPECT_EQ(refusal([&] { apply_settings(u, {parse_assignment("zzz=1", Trust::Lenient)}); }),
            "--set: unknown key 'zzz'");
}

// Switching a choice keeps the values of the keys both alternatives have.
TEST(ParamsTree, SwitchingCarriesTheSharedKeys) {
  Scene s;
  apply_setting(s, "shape.color=blue");
  apply_setting(s, "shape.radius=4");
  apply_setting(s, "shape.kind=box");
  EXPECT_EQ(s.shape.as<BoxParams>().color, "blue");
  EXPECT_EQ(s.shape.as<BoxParams>().width, 2.0);
  apply_setting(s, "shape.kind=box");  // the same alternative again: nothing is reset
  EXPECT_EQ(s.shape.as<BoxParams>().color, "blue");
  apply_setting(s, "shape.kind=circle");
  EXPECT_EQ(s.shape.as<CircleParams>().radius, 1.0);  // the box had none to carry
  EXPECT_EQ(s.shape.as<CircleParams>().color, "blue");
}

// A file that spells an old name is a 0.2.0 file, which held every key: the keys of the
// alternatives it did not choose are dropped. A file in today's tree is read strictly.
TEST(ParamsTree, OldNamesAreReadAndMarkAnOldFile) {
  Scene s;
  params_from_json(s, {{"shape_kind", "box"},
                       {"shape", {{"radius", 9.0}, {"width", 4.0}}},
                       {"shriek", 5.0},
                       {"gamma", 0.9}});
  EXPECT_EQ(s.shape.name(), "box");
  EXPECT_EQ(s.shape.as<BoxParams>().width, 4.0);
  EXPECT_EQ(s.shriek, 2.0);
  Scene t;
  apply_setting(t, "size=3");
  EXPECT_EQ(t.shape.as<CircleParams>().radius, 3.0);
  EXPECT_EQ(refusal([&] {
              params_from_json(t, {{"shape", {{"kind", "box"}, {"radius", 9.0}}}});
            }),
            "config: shape.radius belongs to shape.kind=circle; this run has kind=box");
  EXPECT_EQ(t.shape.name(), "box");  // the selector went first
}

TEST(ParamsTree, ABoxValidatesItsOwnKeys) {
  Scene s;
  apply_setting(s, "shape.radius=-1");
  EXPECT_EQ(refusal([&] { s.shape.params().validate("shape."); }), "shape.radius: must be > 0");
  Scene copy = s;  // a deep copy
  apply_setting(copy, "shape.radius=2");
  EXPECT_EQ(s.shape.as<CircleParams>().radius, -1.0);
  EXPECT_TRUE(s.shape.holds<CircleParams>());
  EXPECT_FALSE(s.shape.holds<BoxParams>());
  EXPECT_THROW((void)s.shape.as<BoxParams>(), std::logic_error);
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
