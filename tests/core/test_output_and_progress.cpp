#include "vtank/core/atomic_file.hpp"
#include "vtank/core/error.hpp"
#include "vtank/core/log.hpp"
#include "vtank/core/progress.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace vtank {
namespace {

std::string read(const std::filesystem::path &path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(AtomicFile, WritesAndReplaces) {
  const auto dir = std::filesystem::temp_directory_path() / "vtank_atomic_test";
  std::filesystem::remove_all(dir);
  const auto path = dir / "sub" / "result.csv";
  write_file_atomically(path, "a,b\n1,2\n");
  EXPECT_EQ(read(path), "a,b\n1,2\n");
  write_file_atomically(path, "new\n");
  EXPECT_EQ(read(path), "new\n");
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, FailedWriterKeepsThePreviousFile) {
  const auto dir = std::filesystem::temp_directory_path() / "vtank_atomic_test2";
  std::filesystem::remove_all(dir);
  const auto path = dir / "result.csv";
  write_file_atomically(path, "old\n");
  EXPECT_THROW(write_file_atomically(path,
                                     [](std::ostream &out) {
                                       out << "half";
                                       throw RunError("diverged");
                                     }),
               RunError);
  EXPECT_EQ(read(path), "old\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                          std::filesystem::directory_iterator()),
            1);
  std::filesystem::remove_all(dir);
}

TEST(Progress, BarShowsPercentAndDurationFormats) {
  Progress progress("turning", 100.0);
  const std::string line = progress.bar_line(50.0);
  EXPECT_NE(line.find("[###############...............]"), std::string::npos) << line;
  EXPECT_NE(line.find(" 50.0%"), std::string::npos) << line;
  EXPECT_EQ(format_duration(3909.0), "1:05:09");
  EXPECT_EQ(format_duration(65.0), "1:05");
  progress.finish();
}

TEST(Log, LevelsParseAndUnknownLevelIsInputError) {
  EXPECT_EQ(log::parse_level("warning"), log::Level::warning);
  EXPECT_EQ(log::parse_level("quiet"), log::Level::quiet);
  try {
    log::parse_level("loud");
    FAIL();
  } catch (const InputError &error) {
    EXPECT_EQ(std::string(error.what()),
              "unknown log level 'loud'; valid levels: debug, info, warning, error, quiet");
  }
}

} // namespace
} // namespace vtank
