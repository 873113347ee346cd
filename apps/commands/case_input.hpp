#pragma once
/// What every case-reading subcommand shares: the case file, `--set` overrides and the
/// `format_version` check.
#include "vtank/core/config/document.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace vtank::apps {

/// The case-file format this vtank reads.
inline constexpr int case_format_version = 1;

struct CaseInput {
  std::filesystem::path file;
  std::vector<std::string> overrides; ///< "key.path=value", applied in order
};

/// Adds the CASE positional argument and the repeatable `--set key.path=value` option.
void add_case_options(CLI::App &command, CaseInput &input);

/// Reads the case, applies the overrides and checks `format_version` (InputError otherwise).
config::Document load_case(const CaseInput &input);

/// Checks that the root table carries the supported `format_version`.
void require_format_version(const config::Table &root);

/// Default output folder of a case: `<folder of the case file>/output`.
std::filesystem::path default_output_directory(const std::filesystem::path &case_file);

} // namespace vtank::apps
