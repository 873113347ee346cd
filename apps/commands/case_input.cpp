#include "commands/case_input.hpp"

namespace vtank::apps {

void add_case_options(CLI::App &command, CaseInput &input) {
  command.add_option("CASE", input.file, "Case file (TOML)")->required();
  command.add_option("--set", input.overrides,
                     "Override a case value, e.g. --set maneuvers[0].rudder_angle_deg=20 "
                     "(repeatable; value in TOML syntax)");
}

config::Document load_case(const CaseInput &input) {
  auto document = config::Document::parse_file(input.file);
  for (const auto &assignment : input.overrides) {
    document.apply_override(assignment);
  }
  require_format_version(document.root());
  return document;
}

void require_format_version(const config::Table &root) {
  const auto *node = root.get("format_version");
  const std::string expected = std::to_string(case_format_version);
  if (node == nullptr) {
    root.fail("", "missing required key 'format_version' (case-file format version; this vtank "
                  "reads format_version = " +
                      expected + ")");
  }
  if (!node->is_integer() || *node->value<long>() != case_format_version) {
    root.fail("format_version",
              "unsupported format_version; this vtank reads format_version = " + expected);
  }
}

std::filesystem::path default_output_directory(const std::filesystem::path &case_file) {
  const auto folder = case_file.parent_path();
  return (folder.empty() ? std::filesystem::path(".") : folder) / "output";
}

} // namespace vtank::apps
