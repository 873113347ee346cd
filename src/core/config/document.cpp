#include "vtank/core/config/document.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

namespace vtank::config {

namespace {

std::string read_file(const std::filesystem::path &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(SourceLocation{path.string(), 0, ""}, "cannot read file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

toml::table parse_text(std::string_view text, const std::string &name) {
  try {
    return toml::parse(text, std::string_view(name));
  } catch (const toml::parse_error &error) {
    const auto &begin = error.source().begin;
    throw InputError(SourceLocation{name, static_cast<int>(begin.line), ""},
                     "malformed TOML: " + std::string(error.description()) + " (column " +
                         std::to_string(begin.column) + ")");
  }
}

/// One step of an override path: a key and an optional array index.
struct PathStep {
  std::string key;
  int index = -1;
};

std::vector<PathStep> split_override_path(std::string_view path, std::string_view assignment) {
  std::vector<PathStep> steps;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    std::string_view part =
        path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start);
    PathStep step;
    if (const auto open = part.find('['); open != std::string_view::npos) {
      const auto close = part.find(']', open);
      int index = -1;
      const auto digits = part.substr(open + 1, close - open - 1);
      const auto [end, error] =
          std::from_chars(digits.data(), digits.data() + digits.size(), index);
      if (close == std::string_view::npos || error != std::errc() ||
          end != digits.data() + digits.size() || index < 0) {
        throw InputError(SourceLocation{"--set", 0, std::string(path)},
                         "bad array index in override '" + std::string(assignment) + "'");
      }
      step.index = index;
      part = part.substr(0, open);
    }
    if (part.empty()) {
      throw InputError(SourceLocation{"--set", 0, std::string(path)},
                       "empty key in override '" + std::string(assignment) + "'");
    }
    step.key = std::string(part);
    steps.push_back(step);
    if (dot == std::string_view::npos) {
      break;
    }
    start = dot + 1;
  }
  return steps;
}

std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

} // namespace

Document Document::parse_file(const std::filesystem::path &path) {
  auto state = std::make_shared<State>();
  state->name = path.string();
  state->path = path;
  state->root = parse_text(read_file(path), state->name);
  return Document(std::move(state));
}

Document Document::parse_string(std::string_view text, std::string name) {
  auto state = std::make_shared<State>();
  state->name = std::move(name);
  state->root = parse_text(text, state->name);
  return Document(std::move(state));
}

void Document::apply_override(std::string_view assignment) {
  const auto equals = assignment.find('=');
  if (equals == std::string_view::npos) {
    throw InputError(SourceLocation{"--set", 0, ""}, "override '" + std::string(assignment) +
                                                         "' is not of the form key.path=value");
  }
  const std::string path = trim(assignment.substr(0, equals));
  const std::string value_text = trim(assignment.substr(equals + 1));
  const auto steps = split_override_path(path, assignment);

  // Parse the value as TOML; a bare word that is not valid TOML is taken as a string.
  toml::table holder;
  try {
    const std::string line = "value = " + value_text;
    holder = toml::parse(std::string_view(line), std::string_view("--set"));
  } catch (const toml::parse_error &) {
    holder = toml::table{};
    holder.insert("value", value_text);
  }

  toml::table *table = &state_->root;
  std::string walked;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const auto &step = steps[i];
    if (!walked.empty()) {
      walked.push_back('.');
    }
    walked.append(step.key);
    const bool last = i + 1 == steps.size();
    if (step.index >= 0) {
      auto *array = table->get_as<toml::array>(step.key);
      if (array == nullptr || static_cast<std::size_t>(step.index) >= array->size()) {
        throw InputError(SourceLocation{"--set", 0, walked},
                         "override '" + std::string(assignment) + "': no element [" +
                             std::to_string(step.index) + "] in '" + walked + "'");
      }
      walked.append(1, '[').append(std::to_string(step.index)).append(1, ']');
      auto &element = (*array)[static_cast<std::size_t>(step.index)];
      if (last) {
        array->replace(array->begin() + step.index, *holder.get("value"));
        break;
      }
      table = element.as_table();
      if (table == nullptr) {
        throw InputError(SourceLocation{"--set", 0, walked}, "override '" +
                                                                 std::string(assignment) + "': '" +
                                                                 walked + "' is not a table");
      }
      continue;
    }
    if (last) {
      table->insert_or_assign(step.key, *holder.get("value"));
      break;
    }
    auto *child = table->get(step.key);
    if (child == nullptr) {
      table = table->insert(step.key, toml::table{}).first->second.as_table();
    } else if (child->is_table()) {
      table = child->as_table();
    } else {
      throw InputError(SourceLocation{"--set", 0, walked}, "override '" + std::string(assignment) +
                                                               "': '" + walked +
                                                               "' is not a table");
    }
  }
  state_->overridden.insert(walked);
}

const toml::node *Document::find(std::string_view key_path) const {
  const toml::node *node = &state_->root;
  for (const auto &step : split_override_path(key_path, key_path)) {
    const auto *table = node->as_table();
    node = table == nullptr ? nullptr : table->get(step.key);
    if (node != nullptr && step.index >= 0) {
      const auto *array = node->as_array();
      node = array == nullptr ? nullptr : array->get(static_cast<std::size_t>(step.index));
    }
    if (node == nullptr) {
      return nullptr;
    }
  }
  return node;
}

Table Document::root() const { return Table(state_, &state_->root, ""); }

Table::Table(std::shared_ptr<const Document::State> document, const toml::table *table,
             std::string key_path)
    : document_(std::move(document)), table_(table), key_path_(std::move(key_path)) {}

std::filesystem::path Table::base_directory() const {
  return document_->path.empty() ? std::filesystem::current_path() : document_->path.parent_path();
}

std::string Table::child_path(std::string_view key) const {
  return key_path_.empty() ? std::string(key) : key_path_ + "." + std::string(key);
}

Table Table::table(std::string_view key) const {
  const auto *node = table_->get(key);
  if (node == nullptr || !node->is_table()) {
    fail(key, node == nullptr ? "missing table" : "expected a table");
  }
  return Table(document_, node->as_table(), child_path(key));
}

Table Table::wrap(const toml::table &child, std::string key_path) const {
  return Table(document_, &child, std::move(key_path));
}

SourceLocation Table::location_of(const toml::node &node, std::string key_path) const {
  if (document_->overridden.count(key_path) != 0) {
    return SourceLocation{"--set", 0, std::move(key_path)};
  }
  const int line = static_cast<int>(node.source().begin.line);
  return SourceLocation{document_->name, line, std::move(key_path)};
}

SourceLocation Table::location() const { return location_of(*table_, key_path_); }

SourceLocation Table::location(std::string_view key) const {
  if (const auto *node = table_->get(key)) {
    return location_of(*node, child_path(key));
  }
  auto where = location();
  where.key_path = child_path(key);
  return where;
}

void Table::fail(std::string_view key, const std::string &message) const {
  throw InputError(key.empty() ? location() : location(key), message);
}

} // namespace vtank::config
