// factor_definitions: repeated sub-schemas written once under the definitions keyword. Every
// expected document is built by hand; the round-trip test expands the references again and
// compares with the input, which holds whatever the names are.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "rig/config.hpp"
#include "rig/config_schema.hpp"

namespace rig::config {
namespace {

constexpr std::size_t kAny = 1;  // factor every repeated object, however small

Json list_of(std::initializer_list<Json> items) {
  Json a = Json::array();
  for (const auto& i : items) a.push_back(i);
  return a;
}

Json number_at_least(double lo) {
  Json s = Json::object();
  s["type"] = "number";
  s["minimum"] = Json(lo);
  return s;
}

// An object schema with one number key, the shape the merge writes for a map.
Json map_of(const std::string& key, double lo) {
  Json s = Json::object();
  s["type"] = "object";
  s["properties"][key] = number_at_least(lo);
  s["additionalProperties"] = false;
  return s;
}

Json document(std::initializer_list<std::pair<const char*, Json>> properties) {
  Json doc = Json::object();
  doc["$schema"] = "http://json-schema.org/draft-07/schema#";
  doc["type"] = "object";
  for (const auto& [k, v] : properties) doc["properties"][k] = v;
  return doc;
}

Json ref(const std::string& name) {
  Json r = Json::object();
  r["$ref"] = Json("#/definitions/" + name);
  return r;
}

// The document with every {"$ref": "#/definitions/x"} replaced by x, recursively.
Json expand(const Json& s, const Json& defs) {
  if (s.is_array()) {
    Json out = Json::array();
    for (const auto& e : s.items()) out.push_back(expand(e, defs));
    return out;
  }
  if (!s.is_object()) return s;
  if (const Json* r = s.find("$ref")) {
    const std::string target = r->dump(0);  // quoted
    const std::string name =
        target.substr(std::string("\"#/definitions/").size(),
                      target.size() - std::string("\"#/definitions/").size() - 1);
    const Json* body = defs.find(name);
    EXPECT_NE(body, nullptr) << target;
    return body ? expand(*body, defs) : Json();
  }
  Json out = Json::object();
  for (const auto& [k, v] : s.members()) {
    if (k != "definitions") out[k] = expand(v, defs);
  }
  return out;
}

TEST(FactorDefinitions, TwoIdenticalSubtreesBecomeOneDefinitionReferencedTwice) {
  const Json doc = document({{"left", map_of("kp", 0.0)}, {"right", map_of("kp", 0.0)}});
  const Json out = factor_definitions(doc, kAny);

  Json expected = document({{"left", ref("left")}, {"right", ref("left")}});
  expected["definitions"]["left"] = map_of("kp", 0.0);
  EXPECT_EQ(out.dump(), expected.dump());
}

TEST(FactorDefinitions, DistinctSubtreesStayInline) {
  // Same keys, one bound differs: not the same schema.
  const Json doc = document({{"left", map_of("kp", 0.0)}, {"right", map_of("kp", 1.0)}});
  EXPECT_EQ(factor_definitions(doc, kAny).dump(), doc.dump());
}

TEST(FactorDefinitions, RepeatsSmallerThanTheThresholdStayInline) {
  const Json doc = document({{"left", map_of("kp", 0.0)}, {"right", map_of("kp", 0.0)}});
  const std::size_t whole = map_of("kp", 0.0).dump(0).size();
  EXPECT_EQ(factor_definitions(doc, whole * 4).dump(), doc.dump());
  EXPECT_TRUE(factor_definitions(doc, whole / 2).find("definitions"));
}

// An object holding a map and a number, none of whose parts equals another.
Json outer_of(const Json& inner) {
  Json s = Json::object();
  s["type"] = "object";
  s["properties"]["inner"] = inner;
  s["properties"]["gain"] = number_at_least(5.0);
  return s;
}

TEST(FactorDefinitions, OnlyTheOutermostRepeatIsFactoredWhenItsPartsOccurNowhereElse) {
  const Json outer = outer_of(map_of("ki", 2.0));
  const Json doc = document({{"a", outer}, {"b", outer}});

  // `inner` occurs twice in the document but once in the one body of `a`.
  Json expected = document({{"a", ref("a")}, {"b", ref("a")}});
  expected["definitions"]["a"] = outer;
  EXPECT_EQ(factor_definitions(doc, kAny).dump(), expected.dump());
}

TEST(FactorDefinitions, PartOfARepeatThatAlsoOccursElsewhereGetsItsOwnDefinition) {
  const Json inner = map_of("ki", 2.0);
  const Json doc = document({{"a", outer_of(inner)}, {"b", outer_of(inner)}, {"c", inner}});

  Json expected = document({{"a", ref("a")}, {"b", ref("a")}, {"c", ref("inner")}});
  expected["definitions"]["a"] = outer_of(ref("inner"));
  expected["definitions"]["inner"] = inner;
  const Json out = factor_definitions(doc, kAny);
  EXPECT_EQ(out.dump(), expected.dump());
  EXPECT_EQ(expand(out, *out.find("definitions")).dump(), doc.dump());
}

TEST(FactorDefinitions, DefaultEnumAndConstValuesAreComparedButNeverFactored) {
  Json value = Json::object();
  value["kp"] = Json(1.0);
  value["ki"] = Json(2.0);
  Json p = Json::object();
  p["type"] = "object";
  p["default"] = value;
  Json q = Json::object();
  q["const"] = value;
  const Json doc = document({{"p", p}, {"q", q}});
  EXPECT_EQ(factor_definitions(doc, kAny).dump(), doc.dump());
}

// allOf: [{if: {properties: {<key>: {const: v}}, required: [<key>]}, then: body}, ...]
Json branches(const char* key, std::initializer_list<std::pair<const char*, Json>> by_value) {
  Json s = Json::object();
  s["type"] = "object";
  Json all = Json::array();
  for (const auto& [value, body] : by_value) {
    Json branch = Json::object();
    branch["if"]["properties"][key]["const"] = value;
    branch["if"]["required"] = list_of({key});
    branch["then"] = body;
    all.push_back(std::move(branch));
  }
  s["allOf"] = std::move(all);
  return s;
}

TEST(FactorDefinitions, ABranchBodyIsNamedByItsKeyAndDiscriminatorValue) {
  // Two discriminator keys, so that only the `pid` body repeats, not the `if` conditions; their
  // {const: pid} does, in 13 compact characters, below the threshold (a map here is ~90).
  const Json pid = map_of("kp", 0.0);
  const Json doc =
      document({{"controller", branches("type", {{"pid", pid}, {"lead", map_of("tau_s", 1.0)}})},
                {"fallback", branches("kind", {{"pid", pid}, {"lead", map_of("tau_s", 2.0)}})}});

  Json expected = document(
      {{"controller",
        branches("type", {{"pid", ref("controller.pid")}, {"lead", map_of("tau_s", 1.0)}})},
       {"fallback",
        branches("kind", {{"pid", ref("controller.pid")}, {"lead", map_of("tau_s", 2.0)}})}});
  expected["definitions"]["controller.pid"] = pid;
  EXPECT_EQ(factor_definitions(doc, 40).dump(), expected.dump());
}

TEST(FactorDefinitions, EqualKeyNamesAtDifferentPlacesGetLongerNames) {
  const auto holder = [](const Json& limits, double k) {
    Json s = Json::object();
    s["type"] = "object";
    s["properties"]["limits"] = limits;
    s["properties"]["k"] = number_at_least(k);
    return s;
  };
  const Json a = map_of("force_N", 0.0);
  const Json b = map_of("force_N", 1.0);
  const Json doc = document({{"w", holder(a, 11.0)},
                             {"x", holder(a, 12.0)},
                             {"y", holder(b, 13.0)},
                             {"z", holder(b, 14.0)}});

  // The first "limits" (document order) takes the short name, the other its path's tail.
  Json expected = document({{"w", holder(ref("limits"), 11.0)},
                            {"x", holder(ref("limits"), 12.0)},
                            {"y", holder(ref("y.limits"), 13.0)},
                            {"z", holder(ref("y.limits"), 14.0)}});
  expected["definitions"]["limits"] = a;
  expected["definitions"]["y.limits"] = b;
  EXPECT_EQ(factor_definitions(doc, kAny).dump(), expected.dump());
}

TEST(FactorDefinitions, DraftFrom2019UsesDefsKeyword) {
  Json doc = document({{"left", map_of("kp", 0.0)}, {"right", map_of("kp", 0.0)}});
  doc["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  const Json out = factor_definitions(doc, kAny);
  EXPECT_EQ(out.find("definitions"), nullptr);
  ASSERT_NE(out.find("$defs"), nullptr);
  EXPECT_NE(out.find("$defs")->find("left"), nullptr);
  EXPECT_EQ(out.find("properties")->find("right")->find("$ref")->dump(), "\"#/$defs/left\"");
}

TEST(FactorDefinitions, RefusesADocumentThatAlreadyHasDefinitions) {
  Json doc = document({{"left", map_of("kp", 0.0)}});
  doc["definitions"]["x"] = map_of("kp", 0.0);
  EXPECT_THROW((void)factor_definitions(doc, kAny), std::invalid_argument);
}

TEST(FactorDefinitions, RecordedIdenticalMapsShareOneDefinitionAndDifferentOnesStayInline) {
  auto rec = std::make_shared<SchemaRecorder>();
  {
    RecordingScope scope(rec);
    auto doc = load_text("a: {kp: 1}\nb: {kp: 2}\nc: {kp: 3}\n", "test.yaml", {});
    ASSERT_TRUE(doc.root);
    Reader& r = *doc.root;
    for (const char* key : {"a", "b"}) {
      auto m = r.child(key);
      (void)m.number("kp", Range::positive());
      m.done();
    }
    auto c = r.child("c");
    (void)c.number("kp", Range::non_negative());
    c.done();
    r.done();
  }
  const Json merged = rec->merge({rec->documents().front().get()});
  const Json out = factor_definitions(schema_document("t", merged), kAny);

  const Json* defs = out.find("definitions");
  ASSERT_NE(defs, nullptr);
  ASSERT_EQ(defs->members().size(), 1u);
  EXPECT_EQ(defs->members().front().first, "a");
  EXPECT_EQ(defs->members().front().second.dump(), merged.find("properties")->find("a")->dump());
  const Json& props = *out.find("properties");
  EXPECT_EQ(props.find("a")->dump(), ref("a").dump());
  EXPECT_EQ(props.find("b")->dump(), ref("a").dump());
  EXPECT_EQ(props.find("c")->dump(), merged.find("properties")->find("c")->dump());
}

}  // namespace
}  // namespace rig::config
