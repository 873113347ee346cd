#include "commands/plots.hpp"

#include "vtank/core/error.hpp"
#include "vtank/core/log.hpp"

#include <cstdlib>
#include <sys/wait.h>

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
  // The tool exits with 3 when no python3 on the machine has matplotlib (it tries the system
  // interpreter itself), 2 on bad input; the shell gives 127 when python3 is missing.
  const std::string command =
      "python3 " + quoted(tool.string()) + " --quiet " + quoted(output.string());
  const int status = std::system(command.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 3 || code == 127) {
    unavailable("python3 with matplotlib is not available (apt-get install python3-matplotlib)");
    return;
  }
  if (code != 0) {
    throw RunError("the plot tool failed on " + output.string() + " (exit code " +
                   std::to_string(code) + ")");
  }
  log::info("plots and report written to {}", output.string());
}

} // namespace vtank::apps
