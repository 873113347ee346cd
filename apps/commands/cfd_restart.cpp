// Monitor files of restarted cfd runs (cfd_restart.hpp).
#if VTANK_HAS_FLOW && VTANK_HAS_IO
#include "commands/cfd_restart.hpp"

#include "vtank/core/atomic_file.hpp"
#include "vtank/core/log.hpp"

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace vtank::apps {
namespace fs = std::filesystem;

namespace {

/// The lines of `file` (empty when it does not exist).
std::vector<std::string> read_lines(const fs::path &file) {
  std::vector<std::string> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

/// A name next to `file` that does not exist yet: <file>.before_restart_<step>[.<k>].
fs::path backup_name(const fs::path &file, std::int64_t step) {
  const std::string base = file.string() + ".before_restart_" + std::to_string(step);
  fs::path candidate(base);
  for (int k = 1; fs::exists(candidate); ++k)
    candidate = base + "." + std::to_string(k);
  return candidate;
}

void continue_file(const fs::path &source, const fs::path &target, double limit,
                   std::int64_t step) {
  const auto lines = read_lines(source);
  if (lines.empty())
    return; // no history: the monitor starts a new file
  std::string kept = lines.front() + "\n";
  std::size_t n_kept = 1;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty())
      continue;
    // Rows are written with 17 significant digits: the first column reads back exactly.
    const double x = std::strtod(lines[i].c_str(), nullptr);
    if (x <= limit) {
      kept += lines[i] + "\n";
      ++n_kept;
    }
  }
  const bool same = fs::exists(target) && fs::equivalent(source, target);
  if (same && n_kept == lines.size())
    return; // exactly the history: append in place
  if (fs::exists(target)) {
    const fs::path backup = backup_name(target, step);
    fs::copy_file(target, backup);
    log::info("restart: kept the previous {} as {}", target.filename().string(),
              backup.filename().string());
  }
  write_file_atomically(target, kept);
}

/// fields.pvd in the output folder: the entries up to the checkpoint (VTU files of a later,
/// interrupted part stay on disk but leave the list; the old list is kept as a backup).
void continue_pvd(const fs::path &pvd, double limit, std::int64_t step) {
  const auto lines = read_lines(pvd);
  std::string kept;
  bool dropped = false;
  for (const auto &line : lines) {
    const auto t = line.find("timestep=\"");
    if (t != std::string::npos && std::strtod(line.c_str() + t + 10, nullptr) > limit) {
      dropped = true;
      continue;
    }
    kept += line + "\n";
  }
  if (!dropped)
    return;
  const fs::path backup = backup_name(pvd, step);
  fs::copy_file(pvd, backup);
  write_file_atomically(pvd, kept);
}

} // namespace

void continue_monitor_files(const fs::path &output, const fs::path &checkpoint,
                            const flow::CheckpointInfo &info, const par::Communicator &comm) {
  if (comm.is_root()) {
    const fs::path parent = fs::absolute(checkpoint).lexically_normal().parent_path();
    const fs::path run = parent.filename() == "checkpoints" ? parent.parent_path() : output;
    const double step = static_cast<double>(info.step);
    for (const char *name : {"residuals.csv", "forces.csv", "probes.csv"}) {
      // residuals.csv rows start with the step/iteration; forces and probes with the
      // iteration (steady) or the time (transient).
      const bool by_step = info.steady || std::string(name) == "residuals.csv";
      fs::path source = run / name;
      if (!fs::exists(source))
        source = output / name;
      continue_file(source, output / name, by_step ? step : info.time, info.step);
    }
    continue_pvd(output / "fields.pvd", info.steady ? step : info.time, info.step);
  }
  comm.barrier();
}

} // namespace vtank::apps
#endif
