#pragma once
/// Declared grammar of one input table (after preCICE): each key is declared once with its type,
/// default, unit, allowed values and doc; the same declaration parses into a typed struct,
/// validates (unknown keys with "did you mean", wrong types, ranges, missing keys), writes the
/// resolved table (defaults filled in) and prints the Markdown reference.
///
///     struct Rudder { double area = 0; double t_R = 0; std::optional<double> f_alpha; };
///     config::Schema<Rudder> s("rudder", "MMG rudder (Yasukawa & Yoshimura 2015)");
///     s.number("area_m2", &Rudder::area).unit("m^2").positive().doc("Rudder area A_R");
///     s.number("t_R", &Rudder::t_R).range(0, 1).defaults(0.387).doc("Steering resistance
///     deduction"); s.number("f_alpha", &Rudder::f_alpha).doc("Normal-force slope; Fujii's formula
///     if absent"); Rudder r = s.parse(document.root().table("rudder"));
#include "vtank/core/config/field.hpp"

#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace vtank::config {

template <class T> class Schema {
public:
  Schema(std::string name, std::string doc) : name_(std::move(name)), doc_(std::move(doc)) {}

  [[nodiscard]] const std::string &name() const { return name_; }
  [[nodiscard]] const std::string &doc() const { return doc_; }

  /// A number (integers accepted); converted from the declared unit to SI.
  Field<T> &number(std::string key, double T::*member);
  /// An optional number: absent leaves the member empty.
  Field<T> &number(std::string key, std::optional<double> T::*member);
  Field<T> &integer(std::string key, int T::*member);
  Field<T> &boolean(std::string key, bool T::*member);
  Field<T> &text(std::string key, std::string T::*member);
  /// An array of numbers, each converted to SI.
  Field<T> &numbers(std::string key, std::vector<double> T::*member);
  /// A nested table. Absent: parsed as an empty table if all its keys have defaults.
  template <class S> Field<T> &table(std::string key, S T::*member, Schema<S> sub);
  /// An array of tables ([[key]]). Absent: empty list unless required().
  template <class S> Field<T> &tables(std::string key, std::vector<S> T::*member, Schema<S> sub);
  /// A model chosen by its `type` from a registry (see vtank/core/registry.hpp).
  template <class Base, class R>
  Field<T> &model(std::string key, std::shared_ptr<Base> T::*member, const R &registry);
  /// An array of models ([[key]] each with a `type`).
  template <class Base, class R>
  Field<T> &models(std::string key, std::vector<std::shared_ptr<Base>> T::*member,
                   const R &registry);

  /// A check across keys, run after parsing; it calls table.fail(key, message) on bad input.
  Schema &check(std::function<void(const T &, const Table &)> rule) {
    checks_.push_back(std::move(rule));
    return *this;
  }

  /// Parses and validates `table`. `resolved` (optional) receives the table with defaults filled
  /// in, in user units. Keys in `extra_keys` are accepted and ignored (e.g. a model's `type`).
  T parse(const Table &table, toml::table *resolved = nullptr,
          const std::vector<std::string> &extra_keys = {}) const;

  /// The resolved table (defaults filled in) without keeping the parsed struct.
  toml::table resolve(const Table &table) const {
    toml::table resolved;
    parse(table, &resolved);
    return resolved;
  }

  /// Markdown reference: a section per table, a row per key.
  void write_markdown(std::ostream &out, const std::string &prefix = "", int level = 2) const;

  [[nodiscard]] std::vector<std::string> keys() const;
  [[nodiscard]] bool has_required_keys() const;

private:
  Field<T> &add(std::string key, FieldKind kind, std::string type_name);

  std::string name_;
  std::string doc_;
  std::vector<std::shared_ptr<Field<T>>> fields_;
  std::vector<std::function<void(const T &, const Table &)>> checks_;
};

} // namespace vtank::config

#include "vtank/core/config/schema_impl.hpp"
