#pragma once
// Out-of-line members of config::Schema (included by schema.hpp).
#include <algorithm>
#include <sstream>

namespace vtank::config {

namespace detail {

/// A number node in the user unit, or an InputError naming the key.
inline double read_number(const Table &table, const std::string &key, const toml::node &node) {
  if (!node.is_number()) {
    table.fail(key, "expected a number, got " + describe_type(node));
  }
  return *node.value<double>();
}

/// An empty table standing for an absent one, so that defaults can be filled in.
inline const toml::table &empty_table() {
  static const toml::table empty;
  return empty;
}

inline std::string default_text(const std::optional<DefaultValue> &value) {
  if (!value) {
    return "";
  }
  struct Visitor {
    std::string operator()(double v) const { return format_number(v); }
    std::string operator()(long v) const { return std::to_string(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string &v) const { return "\"" + v + "\""; }
    std::string operator()(const std::vector<double> &v) const {
      std::vector<std::string> items;
      for (double x : v) {
        items.push_back(format_number(x));
      }
      return "[" + join(items) + "]";
    }
  };
  return std::visit(Visitor{}, *value);
}

inline std::string escape_cell(std::string text) {
  std::string out;
  for (char c : text) {
    out += c == '|' ? std::string("\\|") : std::string(1, c);
  }
  return out;
}

/// Walks the array of tables at `key`: calls parse_element(element table, resolved element or
/// nullptr) for each and stores the resolved array. InputError for a non-array or non-table.
template <class ParseElement>
void parse_array_of_tables(const Table &table, const std::string &key, toml::table *resolved,
                           ParseElement parse_element) {
  const toml::node &node = *table.get(key);
  const auto *array = node.as_array();
  if (array == nullptr) {
    table.fail(key, "expected an array of tables ([[" + key + "]]), got " + describe_type(node));
  }
  toml::array resolved_array;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node &element = (*array)[i];
    const std::string path = table.child_path(key) + "[" + std::to_string(i) + "]";
    if (!element.is_table()) {
      throw InputError(table.location_of(element, path),
                       "expected a table, got " + describe_type(element));
    }
    toml::table element_resolved;
    parse_element(table.wrap(*element.as_table(), path), resolved ? &element_resolved : nullptr);
    resolved_array.push_back(std::move(element_resolved));
  }
  if (resolved) {
    resolved->insert_or_assign(key, std::move(resolved_array));
  }
}

} // namespace detail

template <class T> Field<T> &Schema<T>::add(std::string key, FieldKind kind, std::string type) {
  fields_.push_back(std::make_shared<Field<T>>(std::move(key), kind));
  fields_.back()->type_name_ = std::move(type);
  return *fields_.back();
}

template <class T> Field<T> &Schema<T>::number(std::string key, double T::*member) {
  auto &field = add(std::move(key), FieldKind::number, "number");
  field.parse_ = [member](const Field<T> &f, const Table &table, T &out, toml::table *resolved) {
    const double value = detail::read_number(table, f.key(), *table.get(f.key()));
    f.check_range(table, value);
    out.*member = value * f.to_si();
    if (resolved) {
      resolved->insert_or_assign(f.key(), value);
    }
  };
  field.absent_ = [member](const Field<T> &f, const Table &, T &out, toml::table *resolved) {
    const double value = std::get<double>(*f.default_value());
    out.*member = value * f.to_si();
    if (resolved) {
      resolved->insert_or_assign(f.key(), value);
    }
  };
  return field;
}

template <class T> Field<T> &Schema<T>::number(std::string key, std::optional<double> T::*member) {
  auto &field = add(std::move(key), FieldKind::number, "number");
  field.required_ = false;
  field.parse_ = [member](const Field<T> &f, const Table &table, T &out, toml::table *resolved) {
    const double value = detail::read_number(table, f.key(), *table.get(f.key()));
    f.check_range(table, value);
    out.*member = value * f.to_si();
    if (resolved) {
      resolved->insert_or_assign(f.key(), value);
    }
  };
  field.absent_ = [member](const Field<T> &f, const Table &, T &out, toml::table *resolved) {
    if (f.default_value()) {
      const double value = std::get<double>(*f.default_value());
      out.*member = value * f.to_si();
      if (resolved) {
        resolved->insert_or_assign(f.key(), value);
      }
    } else {
      out.*member = std::nullopt;
    }
  };
  return field;
}

template <class T> Field<T> &Schema<T>::integer(std::string key, int T::*member) {
  auto &field = add(std::move(key), FieldKind::integer, "integer");
  field.parse_ = [member](const Field<T> &f, const Table &table, T &out, toml::table *resolved) {
    const toml::node &node = *table.get(f.key());
    if (!node.is_integer()) {
      table.fail(f.key(), "expected an integer, got " + describe_type(node));
    }
    const long value = *node.value<long>();
    f.check_range(table, static_cast<double>(value));
    out.*member = static_cast<int>(value);
    if (resolved) {
      resolved->insert_or_assign(f.key(), value);
    }
  };
  field.absent_ = [member](const Field<T> &f, const Table &, T &out, toml::table *resolved) {
    const long value = std::get<long>(*f.default_value());
    out.*member = static_cast<int>(value);
    if (resolved) {
      resolved->insert_or_assign(f.key(), value);
    }
  };
  return field;
}

template <class T> Field<T> &Schema<T>::boolean(std::string key, bool T::*member) {
  auto &field = add(std::move(key), FieldKind::boolean, "boolean");
  field.parse_ = [member](const Field<T> &f, const Table &table, T &out, toml::table *resolved) {
    const toml::node &node = *table.get(f.key());
    if (!node.is_boolean()) {
      table.fail(f.key(), "expected a boolean (true or false), got " + describe_type(node));
    }
    out.*member = *node.value<bool>();
    if (resolved) {
      resolved->insert_or_assign(f.key(), out.*member);
    }
  };
  field.absent_ = [member](const Field<T> &f, const Table &, T &out, toml::table *resolved) {
    out.*member = std::get<bool>(*f.default_value());
    if (resolved) {
      resolved->insert_or_assign(f.key(), out.*member);
    }
  };
  return field;
}

template <class T> Field<T> &Schema<T>::text(std::string key, std::string T::*member) {
  auto &field = add(std::move(key), FieldKind::text, "string");
  field.parse_ = [member](const Field<T> &f, const Table &table, T &out, toml::table *resolved) {
    const toml::node &node = *table.get(f.key());
    if (!node.is_string()) {
      table.fail(f.key(), "expected a string, got " + describe_type(node));
    }
    std::string value = *node.value<std::string>();
    f.check_choice(table, value);
    out.*member = value;
    if (resolved) {
      resolved->insert_or_assign(f.key(), value);
    }
  };
  field.absent_ = [member](const Field<T> &f, const Table &, T &out, toml::table *resolved) {
    out.*member = std::get<std::string>(*f.default_value());
    if (resolved) {
      resolved->insert_or_assign(f.key(), out.*member);
    }
  };
  return field;
}

template <class T> Field<T> &Schema<T>::numbers(std::string key, std::vector<double> T::*member) {
  auto &field = add(std::move(key), FieldKind::numbers, "array of numbers");
  field.parse_ = [member](const Field<T> &f, const Table &table, T &out, toml::table *resolved) {
    const toml::node &node = *table.get(f.key());
    const auto *array = node.as_array();
    if (array == nullptr) {
      table.fail(f.key(), "expected an array of numbers, got " + describe_type(node));
    }
    if (f.size_ && array->size() != *f.size_) {
      table.fail(f.key(), "expected " + std::to_string(*f.size_) + " numbers, got " +
                              std::to_string(array->size()));
    }
    std::vector<double> values;
    toml::array user_values;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node &element = (*array)[i];
      const std::string element_key = f.key() + "[" + std::to_string(i) + "]";
      if (!element.is_number()) {
        throw InputError(table.location_of(element, table.child_path(element_key)),
                         "expected a number, got " + describe_type(element));
      }
      const double value = *element.value<double>();
      f.check_range(table, value);
      values.push_back(value * f.to_si());
      user_values.push_back(value);
    }
    out.*member = std::move(values);
    if (resolved) {
      resolved->insert_or_assign(f.key(), std::move(user_values));
    }
  };
  field.absent_ = [member](const Field<T> &f, const Table &, T &out, toml::table *resolved) {
    const auto &values = std::get<std::vector<double>>(*f.default_value());
    (out.*member).clear();
    toml::array user_values;
    for (double value : values) {
      (out.*member).push_back(value * f.to_si());
      user_values.push_back(value);
    }
    if (resolved) {
      resolved->insert_or_assign(f.key(), std::move(user_values));
    }
  };
  return field;
}

template <class T>
template <class S>
Field<T> &Schema<T>::table(std::string key, S T::*member, Schema<S> sub) {
  auto &field = add(std::move(key), FieldKind::table, "table");
  field.doc_ = sub.doc();
  field.required_ = sub.has_required_keys();
  field.parse_ = [member, sub](const Field<T> &f, const Table &table, T &out,
                               toml::table *resolved) {
    const Table child = table.table(f.key());
    toml::table child_resolved;
    out.*member = sub.parse(child, resolved ? &child_resolved : nullptr);
    if (resolved) {
      resolved->insert_or_assign(f.key(), std::move(child_resolved));
    }
  };
  field.absent_ = [member, sub](const Field<T> &f, const Table &table, T &out,
                                toml::table *resolved) {
    const Table child = table.wrap(detail::empty_table(), table.child_path(f.key()));
    toml::table child_resolved;
    out.*member = sub.parse(child, resolved ? &child_resolved : nullptr);
    if (resolved) {
      resolved->insert_or_assign(f.key(), std::move(child_resolved));
    }
  };
  field.document_nested_ = [sub](std::ostream &out, const std::string &prefix, int level) {
    sub.write_markdown(out, prefix, level);
  };
  return field;
}

template <class T>
template <class S>
Field<T> &Schema<T>::tables(std::string key, std::vector<S> T::*member, Schema<S> sub) {
  auto &field = add(std::move(key), FieldKind::tables, "array of tables");
  field.required_ = false;
  field.parse_ = [member, sub](const Field<T> &f, const Table &table, T &out,
                               toml::table *resolved) {
    (out.*member).clear();
    detail::parse_array_of_tables(table, f.key(), resolved,
                                  [&](const Table &element, toml::table *element_resolved) {
                                    (out.*member).push_back(sub.parse(element, element_resolved));
                                  });
  };
  field.absent_ = [member](const Field<T> &, const Table &, T &out, toml::table *) {
    (out.*member).clear();
  };
  field.document_nested_ = [sub](std::ostream &out, const std::string &prefix, int level) {
    sub.write_markdown(out, prefix + "[]", level);
  };
  return field;
}

template <class T>
template <class Base, class R>
Field<T> &Schema<T>::model(std::string key, std::shared_ptr<Base> T::*member, const R &registry) {
  auto &field = add(std::move(key), FieldKind::model, registry.what());
  const R *reg = &registry;
  field.parse_ = [member, reg](const Field<T> &f, const Table &table, T &out,
                               toml::table *resolved) {
    const Table child = table.table(f.key());
    toml::table child_resolved;
    out.*member = reg->create(child, resolved ? &child_resolved : nullptr);
    if (resolved) {
      resolved->insert_or_assign(f.key(), std::move(child_resolved));
    }
  };
  field.absent_ = [member](const Field<T> &, const Table &, T &out, toml::table *) {
    out.*member = nullptr;
  };
  field.choices_ = registry.names();
  field.document_nested_ = [reg](std::ostream &out, const std::string &prefix, int level) {
    reg->write_markdown(out, prefix, level);
  };
  return field;
}

template <class T>
template <class Base, class R>
Field<T> &Schema<T>::models(std::string key, std::vector<std::shared_ptr<Base>> T::*member,
                            const R &registry) {
  auto &field = add(std::move(key), FieldKind::models, "array of " + registry.what() + "s");
  field.required_ = false;
  const R *reg = &registry;
  field.parse_ = [member, reg](const Field<T> &f, const Table &table, T &out,
                               toml::table *resolved) {
    (out.*member).clear();
    detail::parse_array_of_tables(table, f.key(), resolved,
                                  [&](const Table &element, toml::table *element_resolved) {
                                    (out.*member).push_back(reg->create(element, element_resolved));
                                  });
  };
  field.absent_ = [member](const Field<T> &, const Table &, T &out, toml::table *) {
    (out.*member).clear();
  };
  field.choices_ = registry.names();
  field.document_nested_ = [reg](std::ostream &out, const std::string &prefix, int level) {
    reg->write_markdown(out, prefix + "[]", level);
  };
  return field;
}

template <class T> std::vector<std::string> Schema<T>::keys() const {
  std::vector<std::string> names;
  for (const auto &field : fields_) {
    names.push_back(field->key());
  }
  return names;
}

template <class T> bool Schema<T>::has_required_keys() const {
  return std::any_of(fields_.begin(), fields_.end(),
                     [](const auto &field) { return field->is_required(); });
}

template <class T>
T Schema<T>::parse(const Table &table, toml::table *resolved,
                   const std::vector<std::string> &extra_keys) const {
  const auto declared = keys();
  for (auto &&[key, node] : table.raw()) {
    const std::string name(key.str());
    const bool known = std::find(declared.begin(), declared.end(), name) != declared.end() ||
                       std::find(extra_keys.begin(), extra_keys.end(), name) != extra_keys.end();
    if (!known) {
      throw InputError(table.location_of(node, table.child_path(name)),
                       "unknown key '" + name + "'" + did_you_mean(name, declared));
    }
    if (resolved && !extra_keys.empty() &&
        std::find(extra_keys.begin(), extra_keys.end(), name) != extra_keys.end()) {
      resolved->insert_or_assign(name, node);
    }
  }
  T out{};
  for (const auto &field : fields_) {
    if (table.contains(field->key())) {
      field->parse_(*field, table, out, resolved);
    } else if (field->is_required()) {
      std::string what = field->description().empty() ? "" : " (" + field->description() + ")";
      if (field->kind() == FieldKind::table || field->kind() == FieldKind::model) {
        table.fail("", "missing required table '" + field->key() + "'" + what);
      }
      table.fail("", "missing required key '" + field->key() + "'" + what);
    } else {
      field->absent_(*field, table, out, resolved);
    }
  }
  for (const auto &rule : checks_) {
    rule(out, table);
  }
  return out;
}

template <class T>
void Schema<T>::write_markdown(std::ostream &out, const std::string &prefix, int level) const {
  out << std::string(static_cast<std::size_t>(std::clamp(level, 1, 6)), '#') << ' '
      << (prefix.empty() ? name_ : "`[" + prefix + "]` " + name_) << "\n\n";
  if (!doc_.empty()) {
    out << doc_ << "\n\n";
  }
  if (fields_.empty()) {
    out << "(no keys)\n\n";
    return;
  }
  out << "| key | type | default | unit | allowed | description |\n"
      << "|---|---|---|---|---|---|\n";
  for (const auto &field : fields_) {
    std::string allowed = field->range_text();
    if (!field->choices().empty()) {
      allowed = (field->kind() == FieldKind::model || field->kind() == FieldKind::models ? "type: "
                                                                                         : "") +
                join(field->choices(), ", ");
    }
    std::string default_text = detail::default_text(field->default_value());
    if (default_text.empty()) {
      default_text = field->is_required() ? "required" : "optional";
    }
    out << "| `" << field->key() << "` | " << field->type_name() << " | " << default_text << " | "
        << field->user_unit() << " | " << detail::escape_cell(allowed) << " | "
        << detail::escape_cell(field->description()) << " |\n";
  }
  out << "\n";
  for (const auto &field : fields_) {
    if (field->document_nested_) {
      const std::string child = prefix.empty() ? field->key() : prefix + "." + field->key();
      field->document_nested_(out, child, level + 1);
    }
  }
}

} // namespace vtank::config
