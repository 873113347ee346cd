#pragma once
/// The kinds of case the `vtank` command can run, and the reference topics it can print. Each
/// layer that brings a case kind (system-based maneuvers now; CFD later) is bound here.
#include "vtank/core/config/document.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace vtank::apps {

struct CaseKind {
  std::string name;
  /// Validates the whole case and returns it with every default filled in (user units).
  std::function<toml::table(const config::Table &root)> resolve;
  /// Runs the case, writing results under the output folder; returns the exit code.
  std::function<int(const config::Table &root, const std::filesystem::path &output)> run;
};

/// The kind of system-based maneuvering cases (`vtank run`).
const CaseKind &maneuver_case_kind();

/// Reference topics for `vtank doc TOPIC`: topic name -> (one-line summary, writer).
struct DocTopic {
  std::string summary;
  std::function<void(std::ostream &)> write;
};
const std::map<std::string, DocTopic> &doc_topics();

} // namespace vtank::apps
