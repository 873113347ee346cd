// The copy-pastable TOML snippets in the headers of src/maneuver parse and build their models.
#include "vtank/core/config/document.hpp"
#include "vtank/maneuver/case.hpp"
#include "vtank/maneuver/models.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace vtank::maneuver {
namespace {

namespace fs = std::filesystem;
const fs::path source_dir = VTANK_SOURCE_DIR;

std::vector<std::string> snippets(const fs::path &header) {
  std::ifstream in(header);
  std::vector<std::string> out;
  std::string line, block;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("/// ```toml", 0) == 0) {
      inside = true;
      block.clear();
    } else if (inside && line.rfind("/// ```", 0) == 0) {
      inside = false;
      out.push_back(block);
    } else if (inside) {
      block += (line.size() > 4 ? line.substr(4) : std::string()) + "\n";
    }
  }
  return out;
}

const toml::table &first(const config::Table &t, const char *key) {
  return *t.raw()[key].as_array()->front().as_table();
}

TEST(Snippets, EveryHeaderSnippetBuildsItsModel) {
  int n = 0;
  for (const auto &entry : fs::directory_iterator(source_dir / "src/maneuver")) {
    if (entry.path().extension() != ".hpp") {
      continue;
    }
    for (const auto &text : snippets(entry.path())) {
      SCOPED_TRACE(entry.path().filename().string() + ":\n" + text);
      // A parsed string resolves relative paths against the working directory: make the
      // example's ship_file absolute.
      std::string t = text;
      const std::string rel = "\"../../data/ships/";
      if (const auto pos = t.find(rel); pos != std::string::npos) {
        t.replace(pos, rel.size(), "\"" + (source_dir / "data/ships/").string());
      }
      const auto doc = config::Document::parse_string(t, "snippet.toml");
      const config::Table root = doc.root();
      if (root.contains("format_version")) {
        EXPECT_FALSE(parse_case(root).maneuvers.empty());
      } else if (root.contains("maneuvers")) {
        for (const auto &node : *root.raw()["maneuvers"].as_array()) {
          EXPECT_NO_THROW(maneuver_types().create(root.wrap(*node.as_table(), "maneuvers")));
        }
      } else {
        const config::Table ship = root.table("ship");
        if (ship.contains("hull")) {
          EXPECT_NO_THROW(hull_models().create(ship.table("hull")));
        }
        if (ship.contains("rudders")) {
          EXPECT_NO_THROW(rudder_models().create(ship.wrap(first(ship, "rudders"), "rudders")));
        }
        if (ship.contains("propellers")) {
          const config::Table prop = ship.wrap(first(ship, "propellers"), "propellers");
          EXPECT_NO_THROW(open_water_models().create(prop.table("open_water")));
        }
      }
      ++n;
    }
  }
  EXPECT_GE(n, 13);
}

TEST(Snippets, PolynomialHullAbsNamesAreChecked) {
  const auto doc = config::Document::parse_string(R"([hull]
type = "polynomial"
[[hull.Y]]
coefficient = 1.0
v = 2
abs = "w"
)",
                                                  "hull.toml");
  try {
    hull_models().create(doc.root().table("hull"));
    FAIL() << "no error";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("abs lists 'w'"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace vtank::maneuver
