#pragma once
/// Checkpoint/restart of IncompressibleSolver (docs/flow.md, "Stopping and continuing a run").
///
/// A checkpoint is a directory `<name>/` holding `manifest.toml` (format version, rank count,
/// step, time, the [mesh] table of the run) and one binary file `rank_<r>.bin` per rank: a
/// versioned header with the mesh fingerprint of that rank's part (cell, face and halo counts,
/// a hash of the global cell ids and of the geometry bits), the time state (time, step, the
/// next Δt, the last two Δt: variable-step BDF2 reads them), the steady iteration counter and
/// the arrays the next step reads: cell centres, u and p (cells incl. halos), the face fluxes,
/// and for transient runs the old velocity u^{n-1} and old fluxes F^{n-1} (BDF2). An FNV-1a
/// checksum closes each file. Written as `<name>.partial/` (each file as .tmp and renamed),
/// the directory is renamed to `<name>` by rank 0 once every rank finished, so a crash never
/// leaves a half-written checkpoint under the final name.
///
/// Restart needs the same mesh, rank count and decomposition (all checked, InputError naming the
/// file and the mismatch otherwise). To continue on another rank count or mesh, start from the
/// checkpoint through [initial] map_from (flow/restart/field_mapping.hpp): u and p are mapped,
/// the fluxes rebuilt, the first step is implicit Euler.
#include "vtank/flow/incompressible_solver.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace vtank::flow {

/// The manifest of a checkpoint directory.
struct CheckpointInfo {
  std::string directory;
  int format_version = 0;
  int ranks = 0;
  std::int64_t step = 0; ///< time steps (transient) or SIMPLE iterations (steady) done
  double time = 0.0;     ///< simulated time [s] (steady: the iteration count)
  bool steady = false;
  /// TOML text of the [mesh] table of the run that wrote it (mapping rebuilds that mesh).
  std::string mesh_table;
};

/// Collective: writes the state of `solver` into directory `dir` (replacing one of that name).
/// `mesh_table`: TOML text of the case's [mesh] table (stored in the manifest). RunError when a
/// file cannot be written.
void write_solver_checkpoint(const std::string &dir, const IncompressibleSolver &solver,
                             const std::string &mesh_table);

/// Reads `dir`/manifest.toml. InputError naming the file when it is absent or malformed.
[[nodiscard]] CheckpointInfo read_checkpoint_info(const std::string &dir);

/// Collective: restores the state saved in `dir` into a freshly constructed `solver` of the same
/// mesh and decomposition, so that its next advance() continues bit-for-bit as the saved run
/// would have (same settings). Changed settings apply from the next step; a fixed time step
/// (max_courant = 0) takes the settings' dt, the BDF2 coefficients then follow the step ratio;
/// an adaptive one continues from the saved Δt (bounded by max_dt). InputError naming the file
/// when it is missing, truncated, corrupt (checksum), of another format version, from another
/// rank count, mesh or decomposition, or from a steady run for a transient solver (or back).
void restore_solver_checkpoint(const std::string &dir, IncompressibleSolver &solver);

/// u and p of every rank's part of a checkpoint, in global cell order, with the cell centres
/// [m] (the source of a mapped start).
struct CheckpointFields {
  CheckpointInfo info;
  std::vector<Vec3> centres, u;
  std::vector<double> p;
};
/// Reads all rank files of `dir` (any rank count; every rank reads them all). InputError as for
/// restore_solver_checkpoint.
[[nodiscard]] CheckpointFields read_checkpoint_fields(const std::string &dir);

/// Sets the start time of a freshly constructed transient solver (mapped start from a source
/// time) [s]; the first step is then implicit Euler (no old levels).
void set_start_time(IncompressibleSolver &solver, double time);

/// Checkpoints of a run: `<folder>/checkpoints/step_<index, 8 digits>`.
[[nodiscard]] std::string checkpoint_path(const std::string &folder, std::int64_t index);
/// Removes all but the newest `keep` complete checkpoints in `<folder>/checkpoints` and stale
/// `.partial` directories (rank 0 only; others return).
void prune_checkpoints(const std::string &folder, int keep, bool is_root);
/// The newest complete checkpoint in `<folder>/checkpoints`; InputError when there is none.
[[nodiscard]] std::string latest_checkpoint(const std::string &folder);

} // namespace vtank::flow
