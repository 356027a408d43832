#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_support.hpp"

namespace tp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using json = nlohmann::json;

const char* kPlanner = R"(
primitives: {type: dubins, turning_radius_m: 0.5}
global_planner: {type: vd_rrt_star, max_iterations: 3000}
)";

// A flat, obstacle-free 30 m x 30 m synthetic world.
std::string flatConfig(const test::TempDir& dir) {
  return dir
      .write("flat.yaml", "seed: 3\nvehicle: {include: " + test::sourceDir() +
                              "/configs/vehicles/jackal.yaml}\n"
                              "map: {type: synthetic, cells_x: 300, cells_y: 300, resolution_m: "
                              "0.1, amplitude_m: 0.0, obstacle_density: 0.0}\n"
                              "cost_terms: [{type: slope}]\n" +
                              std::string(kPlanner) + "start: [3, 3, 0]\ngoal: [26, 24, 1.5]\n")
      .string();
}

// A flat 30 m x 30 m DEM (ESRI ASCII grid) with a map_server occupancy map: a closed square
// box of obstacles (walls 0.5 m thick) from (18, 18) to (26, 26) m.
std::string boxedConfig(const test::TempDir& dir) {
  std::ostringstream dem;
  dem << "ncols 300\nnrows 300\nxllcorner 0\nyllcorner 0\ncellsize 0.1\nNODATA_value -9999\n";
  for (int r = 0; r < 300; ++r) {
    for (int c = 0; c < 300; ++c) dem << "0 ";
    dem << "\n";
  }
  dir.write("dem.asc", dem.str());
  std::string pgm = "P5\n60 60\n255\n";  // 0.5 m pixels; row 0 is the north edge
  for (int row = 0; row < 60; ++row)
    for (int col = 0; col < 60; ++col) {
      const int ix = col, iy = 59 - row;
      const bool wall = ix >= 36 && ix <= 52 && iy >= 36 && iy <= 52 &&
                        (ix == 36 || ix == 52 || iy == 36 || iy == 52);
      pgm.push_back(char(wall ? 0 : 254));
    }
  dir.write("obstacles.pgm", pgm);
  dir.write("obstacles.yaml",
            "image: obstacles.pgm\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n");
  return dir
      .write("boxed.yaml", "seed: 3\nvehicle: {include: " + test::sourceDir() +
                               "/configs/vehicles/jackal.yaml}\n"
                               "map: {type: files, elevation: dem.asc, occupancy: obstacles.yaml}\n"
                               "cost_terms: [{type: slope}]\n" +
                               std::string(kPlanner) + "start: [3, 3, 0]\ngoal: [22, 22, 0]\n")
      .string();
}

json planJson(const std::string& args, int expected_exit) {
  const auto r = test::runCommand(test::tplan("plan " + args + " --json"));
  EXPECT_EQ(r.exit_code, expected_exit) << r.err;
  return json::parse(r.out);
}

TEST(TplanPlan, ASuccessfulQueryPrintsTheOutcomeLengthCostTimeAndDensePoses) {
  test::TempDir dir;
  const json j = planJson(flatConfig(dir), 0);
  ASSERT_EQ(j["outcome"], "success");
  const double straight = std::hypot(26.0 - 3.0, 24.0 - 3.0);
  EXPECT_GE(j["length_m"].get<double>(), straight);
  EXPECT_GE(j["cost"].get<double>(), j["length_m"].get<double>() - 1e-9);  // J >= length
  EXPECT_GT(j["planning_ms"].get<double>(), 0.0);
  const auto& poses = j["poses"];
  ASSERT_GE(poses.size(), 2u);
  EXPECT_NEAR(poses.front()[0].get<double>(), 3.0, 1e-9);
  EXPECT_NEAR(poses.back()[0].get<double>(), 26.0, 1e-6);
  EXPECT_NEAR(poses.back()[1].get<double>(), 24.0, 1e-6);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    ASSERT_EQ(poses[i].size(), 3u);
    const double step = std::hypot(poses[i][0].get<double>() - poses[i - 1][0].get<double>(),
                                   poses[i][1].get<double>() - poses[i - 1][1].get<double>());
    ASSERT_LE(step, 0.1 + 1e-9) << "pose " << i;
  }
}

TEST(TplanPlan, TheSameConfigAndSeedGiveTheSamePosesAndAnotherSeedAnother) {
  test::TempDir dir;
  const std::string config = flatConfig(dir);
  const json a = planJson(config, 0), b = planJson(config, 0),
             c = planJson(config + " --seed 4", 0);
  EXPECT_EQ(a["poses"], b["poses"]);
  EXPECT_EQ(a["cost"], b["cost"]);
  EXPECT_NE(a["poses"], c["poses"]);
}

TEST(TplanPlan, OutWritesThePictureAndTheJson) {
  test::TempDir dir;
  const auto out = dir.path() / "plan-out";
  const auto r =
      test::runCommand(test::tplan("plan " + flatConfig(dir) + " --out " + out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("success"));
  EXPECT_GT(fs::file_size(out / "plan.png"), 1000u);
  EXPECT_EQ(json::parse(std::ifstream(out / "plan.json"))["outcome"], "success");
}

TEST(TplanPlan, EndpointsOffTheMapOrInObstaclesAndUnreachableGoalsAreTypedFailures) {
  test::TempDir dir;
  const std::string flat = flatConfig(dir), boxed = boxedConfig(dir);
  EXPECT_EQ(planJson(flat + " --start -5,3,0", 1)["outcome"], "start_off_map");
  EXPECT_EQ(planJson(flat + " --goal 3,31,0", 1)["outcome"], "goal_off_map");
  EXPECT_EQ(planJson(boxed + " --start 18.2,22,0", 1)["outcome"], "start_lethal");
  EXPECT_EQ(planJson(boxed + " --goal 26.2,20,0", 1)["outcome"], "goal_lethal");
  const json closed = planJson(boxed, 1);  // the goal inside the box
  EXPECT_EQ(closed["outcome"], "no_path");
  EXPECT_TRUE(closed["cost"].is_null());
  EXPECT_THAT(closed["message"].get<std::string>(), HasSubstr("3000 iterations"));
  // Outside the box the same map is drivable.
  EXPECT_EQ(planJson(boxed + " --goal 10,25,1.5", 0)["outcome"], "success");
}

TEST(TplanPlan, BadOptionsAndAConfigWithoutAPlannerExit2WithTheReason) {
  test::TempDir dir;
  const auto bad = test::runCommand(test::tplan("plan " + flatConfig(dir) + " --start 1,2"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--start '1,2': expected X,Y,YAW"));
  const auto none = test::runCommand(test::tplan("plan " + test::sourceDir() +
                                                 "/configs/primitives/dubins.yaml --start 1,1,0 "
                                                 "--goal 5,5,0"));
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_THAT(none.err, HasSubstr("no global_planner: section"));
}

}  // namespace
}  // namespace tp
