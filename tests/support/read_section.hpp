#pragma once
// Reads one top-level section of a YAML text with a module's reader function, and returns the
// value together with every error the load reported (empty string = none).

#include <gtest/gtest.h>

#include <string>

#include "rig/config.hpp"

namespace rig::testing {

template <class T>
struct Parsed {
  T cfg;
  std::string errors;
};

template <class ReadFn>
auto read_section(const std::string& yaml, const std::string& key, ReadFn read)
    -> Parsed<decltype(read(std::declval<config::Reader&>()))> {
  auto doc = config::load_text(yaml, "test.yaml", {});
  EXPECT_TRUE(doc.root.has_value());
  auto section = doc.root->child(key);
  Parsed<decltype(read(section))> p{read(section), ""};
  doc.root->done();
  p.errors = config::report(*doc.context);
  return p;
}

}  // namespace rig::testing
