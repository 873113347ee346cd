#pragma once
/// The variants of a sweep: key paths and, per variant, the override values (TOML text).
#include "vtank/core/config/document.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace vtank::apps {

struct Variants {
  std::vector<std::string> keys;
  std::vector<std::vector<std::string>> rows;
};

/// Grid of `--vary key=a,b,c` (all combinations, last key fastest), rows of a CSV list (header =
/// key paths), or `samples` Monte Carlo draws of `--perturb key=relative_sd` around the base
/// case's values (normal, seeded). Exactly one of the three may be given (InputError otherwise).
Variants build_variants(const config::Document &base, const std::vector<std::string> &vary,
                        const std::filesystem::path &list, const std::vector<std::string> &perturb,
                        int samples, unsigned long seed);

} // namespace vtank::apps
