// The recording mode of the Reader: declarations made while reading become JSON Schema. Each
// expected fragment is written out by hand from the declarations in the test.
#include <gtest/gtest.h>

#include "rig/config.hpp"
#include "rig/config_schema.hpp"

namespace rig::config {
namespace {

Json parse_list(std::initializer_list<Json> items) {
  Json a = Json::array();
  for (const auto& i : items) a.push_back(i);
  return a;
}

// Reads `text` as one recorded document with `read`, returns the merged schema of all documents.
template <class F>
void read_recorded(const std::shared_ptr<SchemaRecorder>& rec, const std::string& text, F read) {
  RecordingScope scope(rec);
  auto doc = load_text(text, "test.yaml", {});
  ASSERT_TRUE(doc.root);
  read(*doc.root);
}

Json merged(const SchemaRecorder& rec) {
  std::vector<const SchemaObject*> maps;
  for (const auto& d : rec.documents()) maps.push_back(d.get());
  return rec.merge(maps);
}

TEST(SchemaRecorder, ScalarDeclarationsBecomeTypedPropertiesWithRangesDefaultsAndRequired) {
  auto rec = std::make_shared<SchemaRecorder>();
  read_recorded(rec, "kp: 2\n", [](Reader& r) {
    (void)r.number("kp", Range::positive());
    (void)r.integer("n", 1, 8, 4);
    (void)r.boolean("on", true);
    enum class M { a, b };
    (void)r.choice<M>("mode", {{"a", M::a}, {"b", M::b}}, M::b);
    r.done();
  });
  Json expected = Json::object();
  expected["type"] = "object";
  expected["properties"]["kp"]["type"] = "number";
  expected["properties"]["kp"]["exclusiveMinimum"] = Json(0.0);
  expected["properties"]["n"]["type"] = "integer";
  expected["properties"]["n"]["minimum"] = Json(std::int64_t{1});
  expected["properties"]["n"]["maximum"] = Json(std::int64_t{8});
  expected["properties"]["n"]["default"] = Json(std::int64_t{4});
  expected["properties"]["on"]["type"] = "boolean";
  expected["properties"]["on"]["default"] = true;
  expected["properties"]["mode"]["enum"] = parse_list({"a", "b"});
  expected["properties"]["mode"]["default"] = "b";
  expected["required"] = parse_list({"kp"});
  expected["additionalProperties"] = false;
  EXPECT_EQ(merged(*rec).dump(), expected.dump());
}

TEST(SchemaRecorder, KeyIsRequiredOnlyWhenEveryDocumentDeclaredItWithoutDefault) {
  auto rec = std::make_shared<SchemaRecorder>();
  read_recorded(rec, "a: 1\nb: 1\n", [](Reader& r) {
    (void)r.number("a", Range::any());
    if (r.has("b")) (void)r.number("b", Range::closed(0.0, 1.0));
    r.done();
  });
  read_recorded(rec, "a: 1\n", [](Reader& r) {
    (void)r.number("a", Range::closed(-1.0, 0.5));
    if (r.has("b")) (void)r.number("b", Range::closed(0.0, 1.0));
    r.done();
  });
  const Json s = merged(*rec);
  EXPECT_EQ(s.find("required")->dump(), parse_list({"a"}).dump());
  // a: the first declaration has no bounds, so the union has none either.
  EXPECT_EQ(s.find("properties")->find("a")->find("minimum"), nullptr);
  EXPECT_EQ(s.find("properties")->find("b")->find("maximum")->dump(), "1");
}

TEST(SchemaRecorder, DiscriminatorValuesBecomeIfThenBranchesAndRefusedValuesNone) {
  auto rec = std::make_shared<SchemaRecorder>();
  const auto read = [](Reader& r) {
    const auto type = r.text("type");
    if (type == "p") {
      (void)r.number("kp", Range::non_negative());
    } else if (type == "s") {
      (void)r.number("freq_Hz", Range::positive(), 1.0);
    } else {
      r.error("type", "unknown");
      return;
    }
    r.done();
  };
  read_recorded(rec, "type: p\n", read);
  read_recorded(rec, "type: s\n", read);
  read_recorded(rec, "type: bogus\n", read);
  const Json s = merged(*rec);
  EXPECT_EQ(s.find("properties")->find("type")->find("enum")->dump(),
            parse_list({"p", "s"}).dump());
  const auto& branches = s.find("allOf")->items();
  ASSERT_EQ(branches.size(), 2u);
  EXPECT_EQ(branches[0].find("if")->find("properties")->find("type")->find("const")->dump(),
            "\"p\"");
  const Json* then_p = branches[0].find("then");
  EXPECT_NE(then_p->find("properties")->find("kp"), nullptr);
  EXPECT_EQ(then_p->find("properties")->find("freq_Hz"), nullptr);
  EXPECT_EQ(then_p->find("additionalProperties")->dump(), "false");
  EXPECT_EQ(then_p->find("required")->dump(), parse_list({"type", "kp"}).dump());
}

TEST(SchemaRecorder, NestedMapsListsAndIncludesAreRecordedBelowTheirKey) {
  auto rec = std::make_shared<SchemaRecorder>();
  read_recorded(rec, "items: [{x: 1}, {x: 2}]\ninner: {y: 1}\nplant: {z: 1}\n", [](Reader& r) {
    for (auto& e : r.list("items", 1, 4)) {
      (void)e.number("x", Range::any());
      e.done();
    }
    auto inner = r.child("inner");
    (void)inner.number("y", Range::any(), 0.0);
    inner.done();
    auto plant = r.child_or_file("plant");
    (void)plant.number("z", Range::any());
    plant.done();
    r.done();
  });
  const Json s = merged(*rec);
  const Json* items = s.find("properties")->find("items");
  EXPECT_EQ(items->find("minItems")->dump(), "1");
  EXPECT_EQ(items->find("maxItems")->dump(), "4");
  EXPECT_EQ(items->find("items")->find("required")->dump(), parse_list({"x"}).dump());
  EXPECT_EQ(s.find("properties")->find("inner")->find("properties")->find("y")->dump(0),
            Json(Json::Object{{"type", "number"}, {"default", Json(0.0)}}).dump(0));
  const auto& any = s.find("properties")->find("plant")->find("anyOf")->items();
  ASSERT_EQ(any.size(), 2u);
  EXPECT_EQ(any[0].find("type")->dump(), "\"string\"");
  EXPECT_NE(any[1].find("properties")->find("z"), nullptr);
  EXPECT_EQ(rec->includes("plant").size(), 1u);
}

TEST(SchemaRecorder, NothingIsRecordedOutsideARecordingScope) {
  auto rec = std::make_shared<SchemaRecorder>();
  { RecordingScope scope(rec); }
  auto doc = load_text("a: 1\n", "test.yaml", {});
  (void)doc.root->number("a", Range::any());
  EXPECT_TRUE(rec->documents().empty());
  EXPECT_EQ(doc.context->recorder, nullptr);
}

TEST(Json, EscapesStringsAndKeepsInsertionOrder) {
  Json j = Json::object();
  j["z"] = "a\"b\\c\n";
  j["a"] = Json(1.5);
  EXPECT_EQ(j.dump(0), "{\n\"z\": \"a\\\"b\\\\c\\n\",\n\"a\": 1.5\n}");
}

}  // namespace
}  // namespace rig::config
