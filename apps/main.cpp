#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char **argv) {
  CLI::App app{"vtank - virtual towing tank"};
  app.set_version_flag("--version", std::string("vtank ") + VTANK_VERSION);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
