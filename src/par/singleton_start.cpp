// Open MPI settings for a process that no launcher started (see isolate_singleton_start).
#include "vtank/par/communicator.hpp"

#include <unistd.h>

#include <array>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

namespace vtank::par {
namespace {

constexpr const char *session_base_key = "OMPI_MCA_orte_tmpdir_base";
// Which process made the base in session_base_key: a child inherits the variable, and must not
// share its parent's directory any more than two unrelated runs may.
constexpr const char *session_base_owner_key = "VTANK_OMPI_SESSION_BASE_PID";

// Trivially destructible, so that it is still valid when the exit handler runs.
std::array<char, 4096> private_session_base{};

void remove_private_session_base() {
  std::error_code ignored; // at exit there is no one left to tell
  std::filesystem::remove_all(private_session_base.data(), ignored);
}

std::string temporary_directory() {
  for (const char *key : {"TMPDIR", "TEMP", "TMP"}) { // Open MPI's own order
    const char *value = std::getenv(key);
    if (value != nullptr && *value != '\0')
      return value;
  }
  return "/tmp";
}

/// The isolated singleton always names itself job 1, rank 0, so every such process on a host
/// would share one session directory, <tmp>/ompi.<host>.<uid>/jf.0/1/0: two serial runs at once
/// race on making and removing it, and one of them fails in MPI_Init ("A call to mkdir was
/// unable to create the desired directory"). Each process gets a base of its own, removed at
/// exit (a killed process leaves it behind, as Open MPI leaves its own session directories).
void give_private_session_base() {
  const std::string pid = std::to_string(getpid());
  const char *owner = std::getenv(session_base_owner_key);
  const bool inherited = owner != nullptr && pid != owner;
  if (std::getenv(session_base_key) != nullptr && !inherited)
    return; // the user's own choice, or ours from an earlier call
  std::string base = temporary_directory() + "/vtank-mpi-XXXXXX";
  if (base.size() >= private_session_base.size() || mkdtemp(base.data()) == nullptr)
    return; // Open MPI's default base then; it reports its own errors if that fails as well
  std::memcpy(private_session_base.data(), base.c_str(), base.size() + 1);
  setenv(session_base_key, base.c_str(), 1);
  setenv(session_base_owner_key, pid.c_str(), 1);
  std::atexit(remove_private_session_base);
}

} // namespace

bool started_by_launcher() {
  for (const char *launched : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(launched) != nullptr)
      return true;
  }
  return false;
}

void isolate_singleton_start() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised != 0 || started_by_launcher())
    return;                                          // too late to matter, or a launcher's process
  setenv("OMPI_MCA_ess_singleton_isolated", "1", 0); // 0: the user's own value wins
  give_private_session_base();
  // One process has no peer to reach: the ob1 layer with its self transport is all it needs.
  // The default probes the cm layer's network libraries, and the Omni-Path one (libpsm2)
  // polls for hardware in its constructor for ~0.2 s of wall time on a machine without it.
  setenv("OMPI_MCA_pml", "ob1", 0);
}

} // namespace vtank::par
