#pragma once
/// A parsed TOML case file that remembers where every value came from, so that every error can
/// name the file, the line and the key path. `--set key.path=value` overrides are applied here.
#include "vtank/core/error.hpp"

#include <toml++/toml.h>

#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <string_view>

namespace vtank::config {

class Table;

/// Owns the TOML tree of one input file (plus command-line overrides).
class Document {
public:
  /// Reads and parses a file. InputError "FILE:LINE: malformed TOML: ..." on syntax errors,
  /// "FILE: cannot read file" when it cannot be opened.
  static Document parse_file(const std::filesystem::path &path);
  /// Parses text; `name` stands for the file name in messages.
  static Document parse_string(std::string_view text, std::string name);

  /// Applies one override "a.b.c=value" (value in TOML syntax; a bare word is taken as a string).
  /// Array elements are addressed as `name[i]` (0-based). Missing tables are created.
  void apply_override(std::string_view assignment);

  /// The value at a key path ("a.b[0].c"), or nullptr when there is none.
  [[nodiscard]] const toml::node *find(std::string_view key_path) const;

  /// An independent copy (for running variants of one case).
  [[nodiscard]] Document clone() const { return Document(std::make_shared<State>(*state_)); }

  /// The root table.
  [[nodiscard]] Table root() const;
  /// The file this document was read from ("" for parse_string).
  [[nodiscard]] const std::filesystem::path &path() const { return state_->path; }

  struct State {
    std::string name;
    std::filesystem::path path;
    toml::table root;
    std::set<std::string> overridden; ///< key paths set from the command line
  };

private:
  explicit Document(std::shared_ptr<State> state) : state_(std::move(state)) {}
  std::shared_ptr<State> state_;
};

/// A view of one TOML table inside a Document, with its key path (e.g. "ship.hull").
class Table {
public:
  Table(std::shared_ptr<const Document::State> document, const toml::table *table,
        std::string key_path);

  [[nodiscard]] const toml::table &raw() const { return *table_; }
  [[nodiscard]] const std::string &file() const { return document_->name; }
  /// Folder of the input file: relative paths in a case file are resolved against it.
  [[nodiscard]] std::filesystem::path base_directory() const;
  [[nodiscard]] const std::string &key_path() const { return key_path_; }
  /// Full key path of a child key: "ship.hull" + "type" -> "ship.hull.type".
  [[nodiscard]] std::string child_path(std::string_view key) const;

  [[nodiscard]] bool contains(std::string_view key) const { return table_->contains(key); }
  [[nodiscard]] const toml::node *get(std::string_view key) const { return table_->get(key); }
  /// Sub-table `key` (InputError when it is not a table).
  [[nodiscard]] Table table(std::string_view key) const;
  /// Wraps a table node found below this one (e.g. an element of an array of tables).
  [[nodiscard]] Table wrap(const toml::table &child, std::string key_path) const;

  /// Where this table starts.
  [[nodiscard]] SourceLocation location() const;
  /// Where the value of `key` is (falls back to the table's own position).
  [[nodiscard]] SourceLocation location(std::string_view key) const;
  /// Where a node below this table is, with the given key path.
  [[nodiscard]] SourceLocation location_of(const toml::node &node, std::string key_path) const;

  /// Throws InputError at `key` (or at the table when key is empty).
  [[noreturn]] void fail(std::string_view key, const std::string &message) const;

private:
  std::shared_ptr<const Document::State> document_;
  const toml::table *table_;
  std::string key_path_;
};

} // namespace vtank::config
