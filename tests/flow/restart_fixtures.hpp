#pragma once
// Shared by the restart tests: a per-process scratch folder (concurrent ctest runs) and the
// impulsively started channel flow whose transient the restarts continue.
#include "vtank/flow/flow_boundary.hpp"

#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace vtank::flow::test {

/// A fresh folder `name` inside this process's scratch folder `<tmp>/<prefix>_<pid>`, which is
/// removed at exit.
inline std::string restart_temp_dir(const std::string &prefix, const std::string &name) {
  namespace fs = std::filesystem;
  static const fs::path root =
      fs::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()));
  static const struct Remove {
    ~Remove() { fs::remove_all(root); }
  } remove;
  const auto d = root / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

/// Impulsively started channel flow: uniform inlet 1 m/s, pressure outlet, no-slip walls.
inline std::vector<FlowBoundary> impulsive_channel_boundaries() {
  FlowBoundary inlet{"inlet", FlowBoundaryType::velocity_inlet};
  inlet.velocity = fv::PatchValue<Vec3>(Vec3(1.0, 0.0, 0.0));
  return {inlet,
          {"outlet", FlowBoundaryType::pressure_outlet},
          {"bottomWall", FlowBoundaryType::no_slip_wall},
          {"topWall", FlowBoundaryType::no_slip_wall}};
}

} // namespace vtank::flow::test
