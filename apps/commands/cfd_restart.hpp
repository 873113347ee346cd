#pragma once
/// Monitor files of a restarted `vtank cfd` run (docs/flow.md, "Stopping and continuing a run").
/// residuals.csv, forces.csv and probes.csv continue with the full history: the rows of the run
/// that wrote the checkpoint up to the checkpoint's step (residuals; forces/probes of steady
/// runs) or time (forces/probes of transient runs), then the new rows. A file that already
/// holds exactly that history is appended to in place; a file that must change (rows past the
/// checkpoint, from a run that went on before it stopped) is first copied to
/// `<name>.csv.before_restart_<step>` (the user's old file stays intact).
#include "vtank/flow/restart/solver_checkpoint.hpp"
#include "vtank/par/communicator.hpp"

#include <filesystem>

namespace vtank::apps {

/// Rank 0 prepares the files; collective (ends with a barrier). The history is read from the
/// run folder of the checkpoint (`<run>/checkpoints/step_N`), or from `output` when the
/// checkpoint lies elsewhere.
void continue_monitor_files(const std::filesystem::path &output,
                            const std::filesystem::path &checkpoint,
                            const flow::CheckpointInfo &info, const par::Communicator &comm);

} // namespace vtank::apps
