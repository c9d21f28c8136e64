// Loader findings of the fuzzer (tests/fuzz, issue 5), each fixed: the input that crashed the
// loader or produced an error without a position now ends in an error naming file:line:column or
// the --set it came from. The reproducers themselves are replayed from tests/fuzz/regressions/.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "rig/config.hpp"

namespace rig::config {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A private folder holding a sub-folder `rigs`, removed afterwards.
class Folder {
 public:
  Folder()
      : root_(fs::temp_directory_path() / ("rig-fuzz-findings-" + std::to_string(::getpid()))) {
    fs::create_directories(root_ / "rigs");
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  Folder(const Folder&) = delete;
  Folder& operator=(const Folder&) = delete;
  [[nodiscard]] std::string file(const std::string& name) const { return (root_ / name).string(); }

 private:
  fs::path root_;
};

// {plant: inline map or file name, holding {mass_kg: > 0}}
std::vector<Error> plant_errors(const std::string& text, const std::string& name) {
  auto doc = load_text(text, name, {});
  if (doc.root) {
    auto plant = doc.root->child_or_file("plant");
    (void)plant.number("mass_kg", Range::positive());
    plant.done();
    doc.root->done();
  }
  return doc.context->errors;
}

// {gains: {kp: > 0, n: 1..10 = 3}, list: [maps of {name: string}]}
std::vector<Error> errors_of(const std::string& text, const std::vector<std::string>& sets) {
  auto doc = load_text(text, "rig.yaml", sets);
  if (doc.root) {
    if (auto gains = doc.root->optional_child("gains")) {
      (void)gains->number("kp", Range::positive());
      (void)gains->integer("n", 1, 10, 3);
      gains->done();
    }
    for (auto& item : doc.root->list("list", 0, 10)) {
      (void)item.text("name");
      item.done();
    }
    doc.root->done();
  }
  return doc.context->errors;
}

TEST(ConfigFuzzFindings, IncludeNamingAFolderIsAnErrorAtTheKeyNotAThrow) {
  const Folder folder;
  const std::string name = folder.file("rig.yaml");
  std::vector<Error> e;
  ASSERT_NO_THROW(e = plant_errors("x: 1\nplant: rigs\n", name));
  ASSERT_GE(e.size(), 1u);
  EXPECT_EQ(e[0].where, name + ":2:8");
  EXPECT_EQ(e[0].key, "plant");
  EXPECT_EQ(e[0].message, "cannot read 'rigs': is a directory");
}

TEST(ConfigFuzzFindings, IncludeWithAnEmptyNameIsAnErrorAtTheKey) {
  const Folder folder;
  const std::string name = folder.file("rig.yaml");
  std::vector<Error> e;
  ASSERT_NO_THROW(e = plant_errors("plant: \"\"\n", name));
  ASSERT_GE(e.size(), 1u);
  EXPECT_EQ(e[0].where, name + ":1:8");
  EXPECT_EQ(e[0].key, "plant");
  EXPECT_THAT(e[0].message, HasSubstr("names no file"));
}

TEST(ConfigFuzzFindings, LoadingAFolderAsTheRigFileIsAnErrorNotAThrow) {
  const Folder folder;
  Document doc;
  ASSERT_NO_THROW(doc = load(folder.file("rigs"), {}));
  EXPECT_FALSE(doc.root);
  ASSERT_EQ(doc.context->errors.size(), 1u);
  EXPECT_THAT(doc.context->errors[0].message, HasSubstr("is a directory"));
}

TEST(ConfigFuzzFindings, OverrideIndexTooLargeForSizeTIsAnErrorNamingTheSet) {
  for (const std::string set :
       {"list.99999999999999999999.name=b", "list.99999999999999999999=b"}) {
    std::vector<Error> e;
    ASSERT_NO_THROW(e = errors_of("list:\n  - name: a\n", {set})) << set;
    ASSERT_EQ(e.size(), 1u) << set;
    EXPECT_EQ(e[0].where, "--set " + set);
    EXPECT_THAT(e[0].message, HasSubstr("list index 99999999999999999999 is out of range"));
  }
}

TEST(ConfigFuzzFindings, OverrideIntoAnAliasedMapIsRefusedAndLeavesTheOtherAliasAlone) {
  const std::string text = "list:\n  - &c {name: a}\n  - *c\n";
  auto doc = load_text(text, "rig.yaml", {"list.0.name=b"});
  ASSERT_TRUE(doc.root);
  auto items = doc.root->list("list", 0, 10);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].text("name"), "a");
  EXPECT_EQ(items[1].text("name"), "a");
  ASSERT_EQ(doc.context->errors.size(), 1u);
  EXPECT_EQ(doc.context->errors[0].where, "--set list.0.name=b");
  EXPECT_THAT(doc.context->errors[0].message, HasSubstr("'list.0' is shared through a YAML alias"));
}

TEST(ConfigFuzzFindings, OverrideOfAnAliasedScalarIsRefused) {
  const auto e = errors_of("gains: {kp: &k 2, n: *k}\n", {"gains.n=4"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].where, "--set gains.n=4");
  EXPECT_THAT(e[0].message, HasSubstr("'gains.n' is shared through a YAML alias"));
}

TEST(ConfigFuzzFindings, OverrideBesideAnAliasStillApplies) {
  // The alias is elsewhere in the tree: the write reaches an unshared map and goes through.
  auto doc =
      load_text("gains: {kp: 1}\nlist:\n  - &c {name: a}\n  - *c\n", "rig.yaml", {"gains.kp=5"});
  ASSERT_TRUE(doc.root);
  auto gains = doc.root->child("gains");
  EXPECT_DOUBLE_EQ(gains.number("kp", Range::positive()), 5.0);
  EXPECT_TRUE(doc.context->errors.empty()) << report(*doc.context);
}

TEST(ConfigFuzzFindings, UnknownMapCreatedByAnOverrideNamesTheSet) {
  const auto e = errors_of("gains: {kp: 1}\n", {"foo.bar=1"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "foo");
  EXPECT_EQ(e[0].where, "--set foo.bar=1");
  EXPECT_THAT(e[0].message, HasSubstr("unknown key"));
}

TEST(ConfigFuzzFindings, KeyMissingFromAMapAnOverrideCreatedNamesTheSet) {
  // No gains in the file: the override creates {n: 4}, and its required kp is missing.
  const auto e = errors_of("list: []\n", {"gains.n=4"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].key, "gains.kp");
  EXPECT_EQ(e[0].where, "--set gains.n=4");
  EXPECT_THAT(e[0].message, HasSubstr("missing"));
}

TEST(ConfigFuzzFindings, OverrideInsideAMapOfTheFileKeepsTheFilePositionOfOtherKeys) {
  // gains exists in the file (with a mark): its unknown key is still located in the file.
  const auto e = errors_of("gains:\n  kp: 1\n  kpp: 2\n", {"gains.n=4"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].where, "rig.yaml:3:3");
}

TEST(ConfigFuzzFindings, EmptyDocumentIsReportedAtLineOneColumnOne) {
  auto doc = load_text("", "rig.yaml", {});
  EXPECT_FALSE(doc.root);
  ASSERT_EQ(doc.context->errors.size(), 1u);
  EXPECT_EQ(doc.context->errors[0].where, "rig.yaml:1:1");
  EXPECT_EQ(doc.context->errors[0].message, "the top level must be a map");
}

TEST(ConfigFuzzFindings, NonMapDocumentIsReportedWhereItsValueStarts) {
  auto doc = load_text("# a list, not a map\n- a\n", "rig.yaml", {});
  EXPECT_FALSE(doc.root);
  ASSERT_EQ(doc.context->errors.size(), 1u);
  EXPECT_EQ(doc.context->errors[0].where, "rig.yaml:2:1");
  EXPECT_EQ(doc.context->errors[0].message, "the top level must be a map");
}

}  // namespace
}  // namespace rig::config
