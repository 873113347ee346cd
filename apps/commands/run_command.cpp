#include "commands/case_input.hpp"
#include "commands/case_kind.hpp"
#include "commands/commands.hpp"
#include "commands/plots.hpp"

#include "vtank/core/atomic_file.hpp"
#include "vtank/core/config/schema_support.hpp"
#include "vtank/core/error.hpp"
#include "vtank/core/log.hpp"

#include <iostream>
#include <memory>
#include <sstream>

namespace vtank::apps {

namespace {

struct RunSettings {
  CaseInput input;
  std::filesystem::path output;
  std::string plots = "auto";
};

/// Text of resolved_case.toml: provenance comment, then the resolved table.
std::string resolved_case_text(const RunSettings &settings, const toml::table &resolved) {
  std::ostringstream text;
  text << "# Resolved case written by vtank " << VTANK_VERSION << " (every default filled in).\n"
       << "# Case file: " << settings.input.file.string() << "\n";
  for (const auto &assignment : settings.input.overrides) {
    text << "# --set " << assignment << "\n";
  }
  text << resolved << "\n";
  return text.str();
}

int run(const RunSettings &settings) {
  const auto document = load_case(settings.input);
  const auto &kind = maneuver_case_kind();
  const toml::table resolved = kind.resolve(document.root());
  const auto output =
      settings.output.empty() ? default_output_directory(settings.input.file) : settings.output;
  std::filesystem::create_directories(output);
  write_file_atomically(output / "resolved_case.toml", resolved_case_text(settings, resolved));
  log::info("running {} case {} -> {}", kind.name, settings.input.file.string(), output.string());
  const int code = kind.run(document.root(), output);
  if (code == 0 && settings.plots != "off") {
    make_plots(output, settings.plots == "on");
  }
  return code;
}

} // namespace

void add_run_command(CLI::App &app, Action &action) {
  auto *command = app.add_subcommand(
      "run", "Run a system-based maneuvering case (turning circle, zigzag, spiral, stopping, ...)");
  auto settings = std::make_shared<RunSettings>();
  add_case_options(*command, settings->input);
  command->add_option("-o,--output", settings->output,
                      "Output folder (default: <case folder>/output)");
  command
      ->add_option("--plots", settings->plots,
                   "Plots and report via the Python companion tool: auto (if matplotlib is "
                   "available), on (required), off")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  command->callback([settings, &action] { action = [settings] { return run(*settings); }; });
}

void add_check_command(CLI::App &app, Action &action) {
  auto *command = app.add_subcommand("check", "Validate a case file without running it");
  auto input = std::make_shared<CaseInput>();
  add_case_options(*command, *input);
  auto print = std::make_shared<bool>(false);
  command->add_flag("--print", *print, "Print the resolved case (defaults filled in)");
  command->callback([input, print, &action] {
    action = [input, print] {
      const auto document = load_case(*input);
      const toml::table resolved = maneuver_case_kind().resolve(document.root());
      if (*print) {
        std::cout << resolved << "\n";
      }
      log::info("{}: ok", input->file.string());
      return 0;
    };
  });
}

void add_doc_command(CLI::App &app, Action &action) {
  auto *command =
      app.add_subcommand("doc", "Print the case-file reference as Markdown (all topics if none)");
  auto topic = std::make_shared<std::string>();
  command->add_option("TOPIC", *topic, "Reference topic (`vtank doc list` lists them)");
  command->callback([topic, &action] {
    action = [topic] {
      const auto &topics = doc_topics();
      if (*topic == "list") {
        for (const auto &[name, entry] : topics) {
          std::cout << name << "  " << entry.summary << "\n";
        }
        return 0;
      }
      if (topic->empty()) {
        for (const auto &[name, entry] : topics) {
          entry.write(std::cout);
        }
        return 0;
      }
      const auto found = topics.find(*topic);
      if (found == topics.end()) {
        std::vector<std::string> names;
        for (const auto &[name, entry] : topics) {
          names.push_back(name);
        }
        throw InputError("unknown documentation topic '" + *topic +
                         "'; topics: " + config::join(names) + config::did_you_mean(*topic, names));
      }
      found->second.write(std::cout);
      return 0;
    };
  });
}

} // namespace vtank::apps
