// factor_definitions (rig/config_schema.hpp): repeated sub-schemas into the definitions.
#include <algorithm>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "rig/config_schema.hpp"

namespace rig::config {
namespace {

// What a member of a schema object holds (draft-07 core and validation, sections 6.5-6.7 and
// 7.2 of the validation spec): a schema, a map of them, a list of them, or a plain value.
enum class Slot { schema, schema_map, schema_list, value };

Slot slot_of(std::string_view key, const Json& v) {
  static constexpr std::string_view kSchema[] = {"additionalProperties",
                                                 "additionalItems",
                                                 "contains",
                                                 "propertyNames",
                                                 "if",
                                                 "then",
                                                 "else",
                                                 "not",
                                                 "unevaluatedProperties",
                                                 "unevaluatedItems"};
  static constexpr std::string_view kMap[] = {"properties", "patternProperties", "definitions",
                                              "$defs"};
  static constexpr std::string_view kList[] = {"allOf", "anyOf", "oneOf"};
  const auto in = [&](const auto& set) {
    return std::find(std::begin(set), std::end(set), key) != std::end(set);
  };
  if (key == "items") return v.is_array() ? Slot::schema_list : Slot::schema;
  if (in(kSchema)) return Slot::schema;
  if (in(kMap) && v.is_object()) return Slot::schema_map;
  if (in(kList) && v.is_array()) return Slot::schema_list;
  return Slot::value;  // dependencies too: its arrays are no schemas, and it is never generated
}

struct Node {
  std::size_t size = 0;  // compact characters, strictly more than any sub-schema's
  bool object = false;
  const Json* first = nullptr;        // the first occurrence in document order
  std::size_t first_seen = 0;         // its pre-order index
  std::vector<std::string> units;     // the name parts of its path
  std::vector<std::size_t> children;  // sub-schema ids, once per appearance
};

// A branch `allOf: [{if: {properties: {type: {const: pid}}}, then: {...}}]` and its `then` are
// named by the discriminator's value.
std::optional<std::string> branch_value(const Json& element) {
  const Json* cond = element.find("if");
  const Json* props = cond ? cond->find("properties") : nullptr;
  if (!props || !props->is_object() || props->members().size() != 1) return std::nullopt;
  const Json* value = props->members().front().second.find("const");
  if (!value || value->is_object() || value->is_array()) return std::nullopt;
  std::string text = value->dump(0);
  if (text.size() >= 2 && text.front() == '"') text = text.substr(1, text.size() - 2);
  return text;
}

class Factoring {
 public:
  explicit Factoring(std::size_t min_chars) : min_chars_(min_chars) {}

  void intern_document(const Json& doc) { root_ = intern(doc, {}); }

  void choose() {
    std::vector<std::size_t> order(nodes_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    // Larger first is parents before children, so a node's multiplicity is final when reached.
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return nodes_[a].size != nodes_[b].size ? nodes_[a].size > nodes_[b].size : a < b;
    });
    std::vector<std::size_t> uses(nodes_.size(), 0);
    uses[root_] = 1;
    chosen_.assign(nodes_.size(), false);
    for (const auto id : order) {
      const Node& n = nodes_[id];
      chosen_[id] = id != root_ && n.object && n.size >= min_chars_ && uses[id] >= 2;
      // A definition's body is written once, however often it is referenced.
      const std::size_t times = chosen_[id] ? 1 : uses[id];
      for (const auto c : n.children) uses[c] += times;
    }
    name_chosen();
  }

  [[nodiscard]] Json rewrite_document(const Json& doc, const std::string& keyword) const {
    Json out = rewrite(doc);
    if (names_.empty()) return out;
    std::vector<std::pair<std::string, std::size_t>> sorted;
    for (const auto& [id, name] : names_) sorted.emplace_back(name, id);
    std::sort(sorted.begin(), sorted.end());
    Json& defs = out[keyword];
    defs = Json::object();
    for (const auto& [name, id] : sorted) defs[name] = rewrite(*nodes_[id].first);
    return out;
  }

  void set_prefix(std::string prefix) { prefix_ = std::move(prefix); }

 private:
  std::size_t intern(const Json& s, std::vector<std::string> units) {
    const std::size_t seen = seen_++;
    std::vector<std::size_t> children;
    std::size_t size = 2;
    std::string sig;
    if (!s.is_object()) {
      sig = s.dump(0);
      size = sig.size();
    } else {
      // Sorted keys: the same schema written in another key order is the same definition.
      std::vector<const Json::Object::value_type*> members;
      for (const auto& m : s.members()) members.push_back(&m);
      std::sort(members.begin(), members.end(),
                [](const auto* a, const auto* b) { return a->first < b->first; });
      sig = "{";
      const auto child = [&](const Json& c, std::vector<std::string> u) {
        const std::size_t id = intern(c, std::move(u));
        children.push_back(id);
        size += nodes_[id].size + 1;
        return "#" + std::to_string(id);
      };
      for (const auto* m : members) {
        const auto& [key, v] = *m;
        size += key.size() + 3;
        sig += Json(key).dump(0) + ":";
        switch (slot_of(key, v)) {
          case Slot::value: {
            const std::string text = v.dump(0);
            size += text.size();
            sig += text;
            break;
          }
          case Slot::schema:
            sig += child(v, units);
            break;
          case Slot::schema_map: {
            sig += "{";
            size += 2;
            for (const auto& [name, sub] : v.members()) {
              size += name.size() + 3;
              auto u = units;
              u.push_back(name);
              sig += Json(name).dump(0) + ":" + child(sub, std::move(u)) + ",";
            }
            sig += "}";
            break;
          }
          case Slot::schema_list: {
            sig += "[";
            size += 2;
            for (const auto& e : v.items()) {
              auto u = units;
              if (auto b = branch_value(e)) {
                if (u.empty()) {
                  u.push_back(std::move(*b));
                } else {
                  u.back() += "." + *b;
                }
              }
              sig += child(e, std::move(u)) + ",";
            }
            sig += "]";
            break;
          }
        }
        sig += ",";
      }
      sig += "}";
    }
    const auto [it, fresh] = ids_.try_emplace(std::move(sig), nodes_.size());
    if (fresh) {
      Node n;
      n.size = size;
      n.object = s.is_object();
      n.first = &s;
      n.first_seen = seen;
      n.units = std::move(units);
      n.children = std::move(children);
      nodes_.push_back(std::move(n));
    }
    where_[&s] = it->second;
    return it->second;
  }

  void name_chosen() {
    std::vector<std::size_t> ids;
    for (std::size_t id = 0; id < nodes_.size(); ++id) {
      if (chosen_[id]) ids.push_back(id);
    }
    std::sort(ids.begin(), ids.end(), [&](std::size_t a, std::size_t b) {
      return nodes_[a].first_seen < nodes_[b].first_seen;
    });
    std::vector<std::string> taken;
    const auto is_free = [&](const std::string& n) {
      return std::find(taken.begin(), taken.end(), n) == taken.end();
    };
    for (const auto id : ids) {
      std::vector<std::string> units = nodes_[id].units;
      for (auto& u : units) {
        for (auto& c : u) {
          const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                          (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
          if (!ok) c = '_';
        }
      }
      if (units.empty()) units.emplace_back("schema");
      std::string name;
      for (std::size_t k = 1; k <= units.size() && name.empty(); ++k) {
        std::string candidate;
        for (std::size_t i = units.size() - k; i < units.size(); ++i) {
          candidate += (candidate.empty() ? "" : ".") + units[i];
        }
        if (is_free(candidate)) name = candidate;
      }
      for (int suffix = 2; name.empty(); ++suffix) {
        std::string candidate;
        for (const auto& u : units) candidate += (candidate.empty() ? "" : ".") + u;
        candidate += "-" + std::to_string(suffix);
        if (is_free(candidate)) name = candidate;
      }
      taken.push_back(name);
      names_[id] = name;
    }
  }

  // A sub-schema: its reference when it is a definition, else itself rewritten.
  [[nodiscard]] Json sub(const Json& s) const {
    const std::size_t id = where_.at(&s);
    if (const auto it = names_.find(id); it != names_.end()) {
      Json ref = Json::object();
      ref["$ref"] = Json(prefix_ + it->second);
      return ref;
    }
    return rewrite(s);
  }

  [[nodiscard]] Json rewrite(const Json& s) const {
    if (!s.is_object()) return s;
    Json out = Json::object();
    for (const auto& [key, v] : s.members()) {
      Json& o = out[key];
      switch (slot_of(key, v)) {
        case Slot::value:
          o = v;
          break;
        case Slot::schema:
          o = sub(v);
          break;
        case Slot::schema_map:
          o = Json::object();
          for (const auto& [name, e] : v.members()) o[name] = sub(e);
          break;
        case Slot::schema_list:
          o = Json::array();
          for (const auto& e : v.items()) o.push_back(sub(e));
          break;
      }
    }
    return out;
  }

  std::size_t min_chars_;
  std::size_t root_ = 0;
  std::size_t seen_ = 0;
  std::string prefix_;
  std::map<std::string, std::size_t> ids_;
  std::vector<Node> nodes_;
  std::unordered_map<const Json*, std::size_t> where_;
  std::vector<bool> chosen_;
  std::map<std::size_t, std::string> names_;
};

// `definitions` up to draft-07; 2019-09 renamed it `$defs`.
std::string definitions_keyword(const Json& document) {
  const Json* declared = document.find("$schema");
  const std::string uri = declared ? declared->dump(0) : std::string();
  for (const char* old : {"draft-04", "draft-06", "draft-07"}) {
    if (uri.find(old) != std::string::npos) return "definitions";
  }
  return declared ? "$defs" : "definitions";
}

}  // namespace

Json factor_definitions(const Json& document, std::size_t min_chars) {
  const std::string keyword = definitions_keyword(document);
  if (document.find(keyword)) {
    throw std::invalid_argument("factor_definitions: the document already has " + keyword);
  }
  Factoring f(min_chars);
  f.set_prefix("#/" + keyword + "/");
  f.intern_document(document);
  f.choose();
  return f.rewrite_document(document, keyword);
}

}  // namespace rig::config
