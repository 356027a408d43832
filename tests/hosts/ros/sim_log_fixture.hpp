#pragma once

#include <filesystem>
#include <string>

#include "replay_fixtures.hpp"

namespace tp::test {

// The simulator's small scenario with a boulder the prior does not show beyond the LiDAR's 8 m
// (the key replay test's world): its run has repairs to reproduce, not only a seed.
std::string boulderScenario();

// Runs the simulator on `l` (loaded from boulderScenario() plus anything after it), recording
// into `log_dir`; fails the test when the run does not reach its goal or makes no repair.
void recordBoulderRun(const test::Loaded& l, const std::filesystem::path& log_dir);

// `scenario` with its map: replaced by the native map `prior` (a bag carries no prior) and a
// ros: section of `ros` (the text inside the braces).
std::string withPriorAndRos(const std::string& scenario, const std::filesystem::path& prior,
                            const std::string& ros);

}  // namespace tp::test
