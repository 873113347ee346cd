#include "commands/plots.hpp"

#include "vtank/core/error.hpp"
#include "vtank/core/log.hpp"

#include <cstdlib>

namespace vtank::apps {

namespace {

std::string quoted(const std::string &text) {
  std::string out = "'";
  for (char c : text) {
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return out + "'";
}

std::filesystem::path plot_tool() {
  if (const char *path = std::getenv("VTANK_PLOT_TOOL")) {
    return path;
  }
  return std::filesystem::path(VTANK_SOURCE_DIR) / "tools" / "vtank_plot" / "vtank_plot.py";
}

} // namespace

void make_plots(const std::filesystem::path &output, bool required) {
  const auto tool = plot_tool();
  auto unavailable = [required](const std::string &why) {
    if (required) {
      throw RunError("plots requested but " + why);
    }
    log::warning("plots skipped: {}", why);
  };
  if (!std::filesystem::exists(tool)) {
    unavailable("the plot tool " + tool.string() + " is missing (set VTANK_PLOT_TOOL)");
    return;
  }
  if (std::system("python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) {
    unavailable("python3 with matplotlib is not available (apt-get install python3-matplotlib)");
    return;
  }
  const std::string command = "python3 " + quoted(tool.string()) + " " + quoted(output.string());
  if (std::system(command.c_str()) != 0) {
    unavailable("the plot tool failed on " + output.string());
    return;
  }
  log::info("plots and report written to {}", output.string());
}

} // namespace vtank::apps
