#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace tp {
namespace {

using ::testing::HasSubstr;

// The hybrid on a flat 40 m x 24 m world: every post can be driven around.
std::string config(const test::TempDir& dir, const std::string& extra = "") {
  return dir
      .write("hybrid.yaml",
             "seed: 2\nvehicle: {include: " + test::sourceDir() +
                 "/configs/vehicles/jackal.yaml}\n"
                 "map: {type: synthetic, cells_x: 400, cells_y: 240, resolution_m: 0.1, "
                 "amplitude_m: 0.0, obstacle_density: 0.0}\n"
                 "cost_terms: [{type: slope}]\n"
                 "primitives: {type: dubins, lattice_resolution_m: 0.5, heading_bins: 16}\n"
                 "global_planner: {type: vd_rrt_star, max_iterations: 4000}\n"
                 "local_repairer: {type: vd_dstar_lite}\n"
                 "start: [3, 12, 0]\ngoal: [37, 12, 0]\n"
                 // Budgets no machine runs out of (the sanitizer build is ten times slower).
                 "hybrid: {repair_time_s: 60, repair_slice_s: 60, reseed_time_s: 60}\n" +
                 extra)
      .string();
}

TEST(TplanBenchRepair, EveryPostIsRepairedAndEqualsTheOracle) {
  test::TempDir dir;
  const auto r =
      test::runCommand(test::tplan("bench-repair " + config(dir) + " --trials 4 --json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["trials"], 4);
  EXPECT_EQ(j["repaired_fraction"], 1.0);
  EXPECT_EQ(j["oracle_equal_fraction"], 1.0);
  for (const char* k : {"p50", "p99", "max"}) {
    EXPECT_GT(j["repair_ms"][k].get<double>(), 0.0) << k;
    EXPECT_GE(j["tick_ms"][k].get<double>(), j["repair_ms"][k].get<double>()) << k;
  }
  EXPECT_LE(j["repair_ms"]["p50"].get<double>(), j["repair_ms"]["p99"].get<double>());
  // The search primed at seeding time makes each repair cheaper than one from scratch.
  EXPECT_GT(j["expansions_ratio"].get<double>(), 1.0);
}

TEST(TplanBenchRepair, AConfigWithoutARepairerIsBadInput) {
  test::TempDir dir;
  const auto config =
      dir.write("no_repairer.yaml",
                "include: " + test::sourceDir() + "/configs/default.yaml\nlocal_repairer: null\n");
  const auto r = test::runCommand(test::tplan("bench-repair " + config.string() + " --trials 1"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("bench-repair needs global_planner:, local_repairer:"));
}

}  // namespace
}  // namespace tp
