// Helper for the singleton-start test: starts MPI the way vtank's executables do, prints the
// Open MPI session base it was given, whether Open MPI made its session directory there and
// whether MPI is initialised, then holds MPI open until the file named by argv[1] exists (or at
// once for "-"), and finalises. With "without_mpi" as argv[2] it opens its session as `vtank cfd`
// does (MpiSession::Serial::without_mpi).
#include "vtank/par/communicator.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

int main(int argc, char **argv) {
  const bool without_mpi = argc > 2 && std::string(argv[2]) == "without_mpi";
  vtank::par::MpiSession mpi(&argc, &argv,
                             without_mpi ? vtank::par::MpiSession::Serial::without_mpi
                                         : vtank::par::MpiSession::Serial::start_mpi);
  int initialised = 0;
  MPI_Initialized(&initialised);
  const char *base = std::getenv("OMPI_MCA_orte_tmpdir_base");
  bool session_made = false;
  if (base != nullptr && std::filesystem::is_directory(base)) {
    for (const auto &entry : std::filesystem::directory_iterator(base)) {
      session_made = session_made || entry.path().filename().string().rfind("ompi.", 0) == 0;
    }
  }
  std::printf("%s %d %d\n", base != nullptr ? base : "(none)", session_made ? 1 : 0,
              initialised != 0 ? 1 : 0);
  std::fflush(stdout);
  const std::string release = argc > 1 ? argv[1] : "-";
  for (int waited_ms = 0; release != "-" && !std::filesystem::exists(release); waited_ms += 10) {
    if (waited_ms > 60000)
      return 3; // the test never released us
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return 0;
}
