#pragma once
/// Plots and the report come from the Python companion tool (tools/vtank_plot, matplotlib); the
/// C++ run works without it.
#include <filesystem>

namespace vtank::apps {

/// Runs the plot tool on an output folder. When `required` is false a missing Python/matplotlib
/// only logs a warning; when true it is a RunError.
void make_plots(const std::filesystem::path &output, bool required);

} // namespace vtank::apps
