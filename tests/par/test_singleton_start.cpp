// Serial runs started at the same time: each must get an Open MPI session directory of its
// own (an isolated singleton always calls itself job 1, rank 0, so by default they would share
// one and race on making and removing it), and must leave nothing behind.
#include "vtank/par/communicator.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace vtank::par {
namespace {

namespace fs = std::filesystem;

struct ProbeReport {
  std::string session_base;
  bool session_made = false;
  bool mpi_initialised = false;
};

class Probe {
public:
  /// `environment`: a prefix of the command line (`env ...`), empty for this process's own.
  explicit Probe(const std::string &release, const std::string &mode = "start_mpi",
                 const std::string &environment = "")
      : pipe_(popen(
            (environment + std::string(VTANK_SINGLETON_PROBE) + " " + release + " " + mode).c_str(),
            "r")) {}
  Probe(const Probe &) = delete;
  Probe &operator=(const Probe &) = delete;
  ~Probe() {
    if (pipe_ != nullptr)
      pclose(pipe_);
  }

  ProbeReport report() {
    ProbeReport r;
    std::array<char, 4096> line{};
    if (pipe_ != nullptr && std::fgets(line.data(), static_cast<int>(line.size()), pipe_)) {
      std::istringstream in(line.data());
      int made = 0, initialised = 0;
      in >> r.session_base >> made >> initialised;
      r.session_made = made == 1;
      r.mpi_initialised = initialised == 1;
    }
    return r;
  }

  /// The exit status, or -1 when the probe did not exit normally.
  int wait() {
    if (pipe_ == nullptr)
      return -1;
    std::array<char, 256> drain{};
    while (std::fgets(drain.data(), static_cast<int>(drain.size()), pipe_) != nullptr) {
    }
    const int status = pclose(pipe_);
    pipe_ = nullptr;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

private:
  FILE *pipe_;
};

/// Lets waiting probes finish when it goes out of scope, a failed assertion included.
struct ReleaseOnExit {
  fs::path file;
  ~ReleaseOnExit() { std::ofstream(file) << "go\n"; }
};

bool launched_by_mpirun() { return Communicator::world().size() > 1; }

TEST(SingletonStart, ConcurrentRunsGetTheirOwnSessionDirectoriesAndRemoveThem) {
  if (launched_by_mpirun())
    GTEST_SKIP() << "the probes would inherit the launcher's environment";
  const fs::path scratch =
      fs::temp_directory_path() / ("vtank-singleton-test-" + std::to_string(getpid()));
  fs::create_directories(scratch);
  const fs::path release = scratch / "release";

  Probe first(release.string());
  Probe second(release.string());
  const ReleaseOnExit release_on_exit{release}; // destroyed before the probes are waited for
  const ProbeReport a = first.report();
  const ProbeReport b = second.report();
  ASSERT_NE(a.session_base, "");
  ASSERT_NE(a.session_base, "(none)");
  ASSERT_NE(b.session_base, "(none)");
  EXPECT_TRUE(a.mpi_initialised);
  EXPECT_TRUE(b.mpi_initialised);
  EXPECT_NE(a.session_base, b.session_base);
  // Both MPI starts are alive now, and Open MPI made its session tree in each one's base.
  EXPECT_TRUE(a.session_made) << a.session_base;
  EXPECT_TRUE(b.session_made) << b.session_base;
  // Nor do they share this process's base, which they inherited through the environment.
  const char *own = std::getenv("OMPI_MCA_orte_tmpdir_base");
  if (own != nullptr) {
    EXPECT_NE(a.session_base, own);
    EXPECT_NE(b.session_base, own);
  }

  std::ofstream(release) << "go\n";
  EXPECT_EQ(first.wait(), 0);
  EXPECT_EQ(second.wait(), 0);
  EXPECT_FALSE(fs::exists(a.session_base)) << "left behind: " << a.session_base;
  EXPECT_FALSE(fs::exists(b.session_base)) << "left behind: " << b.session_base;
  fs::remove_all(scratch);
}

TEST(SingletonStart, ManyConcurrentStartsAllSucceed) {
  if (launched_by_mpirun())
    GTEST_SKIP() << "the probes would inherit the launcher's environment";
  constexpr int rounds = 6;
  constexpr int at_once = 4;
  int failed = 0;
  for (int round = 0; round < rounds; ++round) {
    std::vector<std::unique_ptr<Probe>> probes;
    for (int i = 0; i < at_once; ++i)
      probes.push_back(std::make_unique<Probe>("-"));
    for (auto &p : probes)
      failed += p->wait() != 0 ? 1 : 0;
  }
  EXPECT_EQ(failed, 0) << "of " << rounds * at_once << " concurrent serial MPI starts";
}

TEST(SingletonStart, SerialSessionWithoutMpiStartsNothing) {
  if (launched_by_mpirun())
    GTEST_SKIP() << "the probe would inherit the launcher's environment";
  // As `vtank cfd` opens its session: a process that no launcher started leaves MPI alone, so
  // it gets no session base, and Open MPI makes nothing in its temporary directory. The probe
  // starts without this process's own base (inherited, it would be replaced only by an MPI start).
  const fs::path scratch =
      fs::temp_directory_path() / ("vtank-serial-test-" + std::to_string(getpid()));
  fs::create_directories(scratch);
  Probe probe("-", "without_mpi",
              "env -u OMPI_MCA_orte_tmpdir_base -u VTANK_OMPI_SESSION_BASE_PID TMPDIR=" +
                  scratch.string() + " ");
  const ProbeReport r = probe.report();
  EXPECT_FALSE(r.mpi_initialised);
  EXPECT_EQ(r.session_base, "(none)");
  EXPECT_EQ(probe.wait(), 0);
  EXPECT_TRUE(fs::is_empty(scratch)) << "something was made in " << scratch;
  // The same start with MPI makes its session there (so the check above can fail).
  Probe with_mpi("-", "start_mpi",
                 "env -u OMPI_MCA_orte_tmpdir_base -u VTANK_OMPI_SESSION_BASE_PID TMPDIR=" +
                     scratch.string() + " ");
  const ProbeReport m = with_mpi.report();
  EXPECT_TRUE(m.mpi_initialised);
  EXPECT_TRUE(m.session_made);
  EXPECT_EQ(fs::path(m.session_base).parent_path(), scratch);
  EXPECT_EQ(with_mpi.wait(), 0);
  fs::remove_all(scratch);
}

TEST(SingletonStart, StartedByLauncherReadsTheLaunchersVariables) {
  // Each launcher's variable alone marks a launched process (restored afterwards).
  for (const char *key : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    const char *before = std::getenv(key);
    const std::string kept = before != nullptr ? before : "";
    unsetenv(key);
    const bool others = started_by_launcher();
    setenv(key, "0", 1);
    EXPECT_TRUE(started_by_launcher()) << key;
    if (before != nullptr)
      setenv(key, kept.c_str(), 1);
    else
      unsetenv(key);
    if (!others && before == nullptr) {
      EXPECT_FALSE(started_by_launcher()) << key;
    }
  }
}

} // namespace
} // namespace vtank::par
