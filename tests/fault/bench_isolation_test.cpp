// A plugin that calls std::abort() takes down only its trial's worker process: the bench
// records that trial as `crash` with the signal and goes on with the others.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_support.hpp"

namespace tp::fault {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string benchConfig(const std::filesystem::path& abort_config) {
  const std::string src = test::sourceDir() + "/configs/";
  return "name: isolation\nbase: " + src +
         "default.yaml\n"
         "maps: {count: 1, seed: 11, cells_x: 120, cells_y: 120, resolution_m: 0.1, "
         "obstacle_density: [0.02, 0.04]}\n"
         "pairs: {per_map: 1, min_distance_m: 4, max_distance_m: 5, margin_m: 2}\n"
         "trial: {time_limit_s: 120}\n"
         "output: {runs: none}\n"
         "planners:\n"
         "  - {name: aborts, label: Aborts, config: " +
         abort_config.string() +
         "}\n"
         "  - {name: hybrid, label: Hybrid, config: " +
         src +
         "hybrid.yaml, overrides: {global_planner: {max_iterations: 1500}, "
         "hybrid: {reseed_iterations: 1000}}}\n";
}

TEST(BenchIsolation, APluginThatAbortsEndsItsTrialAsACrashAndTheBenchGoesOn) {
  test::TempDir dir;
  // The hybrid's config with the fault planner in place of VD-RRT*.
  const auto abort_config =
      dir.write("abort.yaml", "include: " + test::sourceDir() +
                                  "/configs/hybrid.yaml\n"
                                  "plugin_dirs: [" TP_FAULT_PLUGIN_DIR
                                  "]\n"
                                  "global_planner: {type: fault_planner, fault: abort_plan}\n");
  const auto config = dir.write("bench.yaml", benchConfig(abort_config));
  const auto out = dir / "out";
  const auto r = test::runCommand(std::string(TP_TPLAN) + " bench " + config.string() + " --out " +
                                  out.string() + " --jobs 1 --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::ifstream csv(out / "trials.csv");
  ASSERT_TRUE(csv) << r.err;
  std::string line, aborts, hybrid;
  int rows = -1;  // the header
  while (std::getline(csv, line)) {
    ++rows;
    if (line.find("aborts") != std::string::npos) aborts = line;
    if (line.find(",hybrid,") != std::string::npos) hybrid = line;
  }
  EXPECT_EQ(rows, 2);
  EXPECT_THAT(aborts, HasSubstr(",crash,"));
  EXPECT_THAT(aborts, HasSubstr("signal 6"));
  ASSERT_FALSE(hybrid.empty());
  EXPECT_THAT(hybrid, Not(HasSubstr(",crash,")));
  EXPECT_TRUE(std::filesystem::exists(out / "summary.json"));
}

}  // namespace
}  // namespace tp::fault
