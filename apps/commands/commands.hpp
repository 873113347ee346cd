#pragma once
/// Subcommands of the `vtank` command. Each adds itself to the CLI11 application.
#include <CLI/CLI.hpp>

namespace vtank::apps {

/// `vtank mesh check|convert ...` (CFD core). Defined in mesh_command.cpp.
void add_mesh_command(CLI::App &app);

} // namespace vtank::apps
