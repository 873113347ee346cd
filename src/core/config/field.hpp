#pragma once
/// One declared key of a config::Schema: its type, default, unit, allowed values and doc.
#include "vtank/core/config/document.hpp"

#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <variant>
#include <vector>

namespace vtank::config {

template <class T> class Schema;

enum class FieldKind { number, integer, boolean, text, numbers, table, tables, model, models };

/// A default value as the user would write it (in the user unit, before conversion to SI).
using DefaultValue = std::variant<double, long, bool, std::string, std::vector<double>>;

/// Builder returned by the Schema declarations: `s.number("L_m", &Ship::L).unit("m").positive()`.
template <class T> class Field {
public:
  Field(std::string key, FieldKind kind) : key_(std::move(key)), kind_(kind) {}

  Field &doc(std::string text) {
    doc_ = std::move(text);
    return *this;
  }
  /// The unit the user writes. "deg", "deg/s", "kn" and "rpm" are converted to SI on parsing.
  Field &unit(std::string user_unit);
  /// Closed interval [lo, hi] in the user unit.
  Field &range(double lo, double hi) {
    lo_ = lo;
    hi_ = hi;
    return *this;
  }
  Field &positive() {
    lo_ = 0.0;
    lo_open_ = true;
    return *this;
  }
  Field &non_negative() {
    lo_ = 0.0;
    return *this;
  }
  Field &at_least(double lo) {
    lo_ = lo;
    return *this;
  }
  Field &at_most(double hi) {
    hi_ = hi;
    return *this;
  }
  Field &one_of(std::vector<std::string> values) {
    choices_ = std::move(values);
    return *this;
  }
  /// Required length of an array of numbers.
  Field &size(std::size_t n) {
    size_ = n;
    return *this;
  }
  Field &defaults(double value) { return set_default(value); }
  Field &defaults(int value) {
    return kind_ == FieldKind::integer ? set_default(static_cast<long>(value))
                                       : set_default(static_cast<double>(value));
  }
  Field &defaults(bool value) { return set_default(value); }
  Field &defaults(const char *value) { return set_default(std::string(value)); }
  Field &defaults(std::string value) { return set_default(std::move(value)); }
  Field &defaults(std::vector<double> value) { return set_default(std::move(value)); }
  /// The key must be present (the default for plain values without a default).
  Field &required() {
    required_ = true;
    return *this;
  }
  /// The key may be absent (members of type std::optional, tables, models).
  Field &optional() {
    required_ = false;
    return *this;
  }

  [[nodiscard]] const std::string &key() const { return key_; }
  [[nodiscard]] FieldKind kind() const { return kind_; }
  [[nodiscard]] const std::string &description() const { return doc_; }
  [[nodiscard]] const std::string &user_unit() const { return unit_; }
  [[nodiscard]] double to_si() const { return to_si_; }
  [[nodiscard]] const std::optional<DefaultValue> &default_value() const { return default_; }
  [[nodiscard]] bool is_required() const { return required_ && !default_; }
  [[nodiscard]] const std::vector<std::string> &choices() const { return choices_; }
  [[nodiscard]] const std::string &type_name() const { return type_name_; }

  /// "must be > 0 m", "must be in [0, 35] deg", "" when unconstrained.
  [[nodiscard]] std::string range_text() const;
  /// Checks a number given in the user unit against the declared range.
  void check_range(const Table &table, double value) const;
  /// Checks a string against one_of().
  void check_choice(const Table &table, const std::string &value) const;

private:
  friend class Schema<T>;
  Field &set_default(DefaultValue value) {
    default_ = std::move(value);
    return *this;
  }

  std::string key_;
  FieldKind kind_;
  std::string doc_;
  std::string unit_;
  std::string type_name_;
  double to_si_ = 1.0;
  std::optional<double> lo_, hi_;
  bool lo_open_ = false;
  std::vector<std::string> choices_;
  std::optional<std::size_t> size_;
  std::optional<DefaultValue> default_;
  bool required_ = true;

  /// Parses the present key into the struct; adds the value (user units) to `resolved`.
  std::function<void(const Field &, const Table &, T &, toml::table *)> parse_;
  /// Applies the default (or leaves an optional member empty) when the key is absent.
  std::function<void(const Field &, const Table &, T &, toml::table *)> absent_;
  /// Writes the reference of a nested table/model (empty for plain values).
  std::function<void(std::ostream &, const std::string &prefix, int level)> document_nested_;
};

} // namespace vtank::config

#include "vtank/core/config/field_impl.hpp"
