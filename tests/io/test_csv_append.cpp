// CsvMonitor's append mode (restarts continue residuals/forces/probes files): rows follow the
// existing content, a missing file starts with the header, other columns are an InputError
// naming the file.
#include "vtank/core/error.hpp"
#include "vtank/io/csv_monitor.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace vtank;
namespace fs = std::filesystem;

namespace {
std::string read(const fs::path &p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
} // namespace

TEST(CsvMonitorAppend, ContinuesAnExistingFile) {
  const fs::path file = fs::temp_directory_path() / "vtank_csv_append.csv";
  fs::remove(file);
  {
    io::CsvMonitor m(file.string(), {"step", "x"}, true, true); // absent: header first
    const double row[] = {1.0, 0.5};
    m.row(row);
  }
  {
    io::CsvMonitor m(file.string(), {"step", "x"}, true, true);
    const double row[] = {2.0, 0.25};
    m.row(row);
  }
  EXPECT_EQ(read(file), "step,x\n1,0.5\n2,0.25\n");
  try {
    io::CsvMonitor m(file.string(), {"step", "y"}, true, true);
    FAIL() << "other columns accepted";
  } catch (const InputError &e) {
    EXPECT_EQ(
        std::string(e.what()).rfind(file.string() + ":1: cannot continue this monitor file", 0), 0u)
        << e.what();
  }
  EXPECT_EQ(read(file), "step,x\n1,0.5\n2,0.25\n"); // left intact
}
