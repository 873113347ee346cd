#pragma once
/// A typed registry of models: name -> factory + parameter schema + one-line doc (after
/// OpenFOAM's `type` key, minus its macro tables). Registration is explicit: each layer has a
/// `register_builtin_...()` function that adds its models.
///
///     Registry<HullModel> hulls("hull model");
///     hulls.add<MmgHull>("mmg", "MMG 3-DOF hull (Yasukawa & Yoshimura 2015)", mmg_hull_schema(),
///                        [](const MmgHullParameters &p) { return std::make_shared<MmgHull>(p); });
///     std::shared_ptr<HullModel> hull = hulls.create(case_root.table("hull"));  // reads `type`
#include "vtank/core/config/schema.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

namespace vtank {

template <class Base> class Registry {
public:
  /// `what` names the kind of model in messages and docs, e.g. "hull model".
  explicit Registry(std::string what) : what_(std::move(what)) {}

  /// Registers a model type. The schema declares the keys of its table (besides `type`).
  template <class Concrete, class Params>
  void add(std::string name, std::string doc, config::Schema<Params> schema,
           std::type_identity_t<std::function<std::shared_ptr<Concrete>(const Params &)>> factory) {
    Entry entry;
    entry.doc = std::move(doc);
    entry.create = [schema, factory](const config::Table &table,
                                     toml::table *resolved) -> std::shared_ptr<Base> {
      return factory(schema.parse(table, resolved, {"type"}));
    };
    entry.document = [schema](std::ostream &out, const std::string &prefix, int level) {
      schema.write_markdown(out, prefix, level);
    };
    entries_[std::move(name)] = std::move(entry);
  }

  /// Builds the model described by `table` (its `type` key picks the entry). Unknown or missing
  /// type: InputError listing the valid types and the nearest one.
  std::shared_ptr<Base> create(const config::Table &table, toml::table *resolved = nullptr) const {
    const auto *type_node = table.get("type");
    if (type_node == nullptr) {
      table.fail("", "missing required key 'type' (the " + what_ +
                         "; valid types: " + config::join(names()) + ")");
    }
    if (!type_node->is_string()) {
      table.fail("type", "expected a string, got " + config::describe_type(*type_node));
    }
    const std::string type = *type_node->value<std::string>();
    const auto found = entries_.find(type);
    if (found == entries_.end()) {
      table.fail("type", "unknown " + what_ + " '" + type + "'; valid types: " +
                             config::join(names()) + config::did_you_mean(type, names()));
    }
    return found->second.create(table, resolved);
  }

  [[nodiscard]] bool contains(const std::string &name) const { return entries_.count(name) != 0; }
  [[nodiscard]] const std::string &what() const { return what_; }
  [[nodiscard]] std::vector<std::string> names() const {
    std::vector<std::string> list;
    for (const auto &[name, entry] : entries_) {
      list.push_back(name);
    }
    return list;
  }
  [[nodiscard]] const std::string &doc(const std::string &name) const {
    return entries_.at(name).doc;
  }

  /// One section per registered type.
  void write_markdown(std::ostream &out, const std::string &prefix, int level) const {
    for (const auto &[name, entry] : entries_) {
      out << std::string(static_cast<std::size_t>(std::clamp(level, 1, 6)), '#') << " `[" << prefix
          << "]` type = \"" << name << "\" (" << what_ << ")\n\n"
          << entry.doc << "\n\n";
      entry.document(out, prefix, level + 1);
    }
  }

private:
  struct Entry {
    std::string doc;
    std::function<std::shared_ptr<Base>(const config::Table &, toml::table *)> create;
    std::function<void(std::ostream &, const std::string &, int)> document;
  };
  std::string what_;
  std::map<std::string, Entry> entries_;
};

} // namespace vtank
