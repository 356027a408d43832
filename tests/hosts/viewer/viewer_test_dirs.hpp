#pragma once

#include <filesystem>
#include <string>

#include "test_support.hpp"

namespace tp::viewer::test_dirs {

// A run directory as `tplan run --out` leaves it (summary.json, trajectory.csv, a PNG, a
// view/ with a manifest and one layer), and a bench directory with one such trial.
void makeRun(const std::filesystem::path& dir, const std::string& outcome = "collision");
void makeBench(const std::filesystem::path& dir);
std::string readText(const std::filesystem::path& file);

}  // namespace tp::viewer::test_dirs
