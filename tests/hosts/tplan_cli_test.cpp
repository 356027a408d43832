#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "test_support.hpp"
#include "tp/interface_version.hpp"

namespace tp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(TplanCli, PluginsJsonListsEveryPluginWithItsSchema) {
  const auto r = test::runCommand(test::tplan("plugins --json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto list = nlohmann::json::parse(r.out);
  ASSERT_TRUE(list.is_array());
  const auto slope =
      std::find_if(list.begin(), list.end(), [](auto& p) { return p["type"] == "slope"; });
  ASSERT_NE(slope, list.end());
  EXPECT_EQ((*slope)["kind"], "cost_term");
  EXPECT_EQ((*slope)["interface_version"], kInterfaceVersion);
  EXPECT_TRUE((*slope)["version"].is_string());
  const auto& tau = (*slope)["params"][0];
  for (const char* key : {"name", "type", "default", "unit", "min", "max", "doc"})
    EXPECT_TRUE(tau.contains(key)) << key;
  EXPECT_EQ(tau["name"], "tau_slope");
  EXPECT_EQ(tau["default"], 1.0);
}

TEST(TplanCli, ValidateAcceptsTheDefaultConfig) {
  const auto r =
      test::runCommand(test::tplan("validate " + test::sourceDir() + "/configs/default.yaml"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("ok"));
}

// Every pipeline config the project ships validates, in one call (several files at once).
TEST(TplanCli, ValidateAcceptsEveryShippedConfigAtOnce) {
  std::string files;
  for (const char* dir : {"configs", "configs/planners", "configs/primitives"})
    for (const auto& e : fs::directory_iterator(test::sourceDir() + "/" + dir))
      if (e.path().extension() == ".yaml") files += " " + e.path().string();
  const auto r = test::runCommand(test::tplan("validate" + files));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("rrtx.yaml: ok"));
  EXPECT_THAT(r.out, HasSubstr("hybrid.yaml: ok"));
}

TEST(TplanCli, ValidateReportsThreeMistakesWithLineAndColumnAndExits2) {
  test::TempDir dir;
  std::ifstream in(test::sourceDir() + "/configs/default.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("include: vehicles/jackal.yaml"), 29,
               "include: " + test::sourceDir() + "/configs/vehicles/jackal.yaml");
  text.replace(text.find("c_high: 1.0"), 11, "c_high: -2");
  text.replace(text.find("tau_slope"), 9, "tau_slop");
  text.replace(text.find("resolution_m"), 12, "resolution");
  const auto file = dir.write("bad.yaml", text);
  const auto r = test::runCommand(test::tplan("validate " + file.string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:"));
  EXPECT_THAT(r.err, HasSubstr("cost_model.c_high: -2 is out of range; allowed [0, 1000000]"));
  EXPECT_THAT(r.err, HasSubstr("unknown key 'tau_slop'; did you mean 'tau_slope'?"));
  EXPECT_THAT(r.err, HasSubstr("unknown key 'resolution'; did you mean 'resolution_m'?"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 3) << r.err;
}

// The default scenario's sections on a small flat world of `cells_x` x 120 cells, from (3, 6)
// to (goal_x, 6).
fs::path smallScenario(const test::TempDir& dir, int cells_x, double goal_x,
                       const std::string& extra = "") {
  return dir.write(
      "small.yaml",
      "include: " + test::sourceDir() +
          "/configs/default.yaml\nmap: {type: synthetic, cells_x: " + std::to_string(cells_x) +
          ", cells_y: 120, resolution_m: 0.1, amplitude_m: 0.3, "
          "obstacle_density: 0.0}\n" +
          extra + "start: [3.0, 6.0, 0.0]\ngoal: [" + std::to_string(goal_x) + ", 6.0, 0.0]\n");
}

TEST(TplanCli, RunDrivesTheScenarioAndWritesACompleteOutputDirectory) {
  // The default scenario on a 24 m x 12 m world: the same sections, a short drive.
  test::TempDir dir;
  const auto config =
      smallScenario(dir, 240, 20.0, "global_planner: {type: vd_rrt_star, max_iterations: 3000}\n");
  const auto out = dir / "run";
  const auto r =
      test::runCommand(test::tplan("run " + config.string() + " --seed 4 --out " + out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_EQ(summary, nlohmann::json::parse(r.out));  // printed and written alike
  EXPECT_EQ(summary["outcome"], "success");
  EXPECT_EQ(summary["seed"], 4);
  for (const char* key : {"failure_where", "path_length_m", "path_cost", "planning_cpu_ms",
                          "sim_time_s", "wall_time_s", "repairs", "repairs_per_100m", "tick_ms",
                          "oracle_cost", "feasible", "commit"})
    EXPECT_TRUE(summary.contains(key)) << key;
  for (const char* key : {"p50", "p99", "max"}) EXPECT_TRUE(summary["tick_ms"].contains(key));
  EXPECT_TRUE(summary["tick_ms"]["modules"].contains("fusion"));
  EXPECT_GT(summary["path_length_m"].get<double>(), 16.0);
  for (const char* file : {"trajectory.csv", "plans.png", "world_elevation.png", "world_soil.png",
                           "prior_elevation.png", "mapped_elevation.png"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_THAT(e.path().filename().string(), ::testing::Not(HasSubstr("staging")));
}

TEST(TplanCli, RunRefusesToRecordIntoADirectoryThatHoldsSomething) {
  test::TempDir dir;
  const auto config = smallScenario(dir, 120, 9.0);
  fs::create_directories(dir / "log");
  dir.write("log/keep.txt", "mine");
  const auto r =
      test::runCommand(test::tplan("run " + config.string() + " --record " +
                                   (dir / "log").string() + " --out " + (dir / "run").string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr((dir / "log").string()));
  EXPECT_FALSE(fs::exists(dir / "run"));
  EXPECT_TRUE(fs::exists(dir / "log" / "keep.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "log"), fs::directory_iterator{}), 1);
}

TEST(TplanCli, RunRefusesAConfigWithoutTheHybridsPlanners) {
  test::TempDir dir;
  const auto config =
      dir.write("no_repairer.yaml",
                "include: " + test::sourceDir() + "/configs/default.yaml\nlocal_repairer: null\n");
  const auto r =
      test::runCommand(test::tplan("run " + config.string() + " --out " + (dir / "run").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("needs primitives:, global_planner: and local_repairer:"));
  EXPECT_FALSE(fs::exists(dir / "run"));
}

TEST(TplanCli, BadInputLeavesNoOutputBehind) {
  test::TempDir dir;
  const auto bad = dir.write("bad.yaml", "vehicle: [\n");
  const auto r =
      test::runCommand(test::tplan("run " + bad.string() + " --out " + (dir / "run").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:2:1: YAML syntax error"));
  EXPECT_FALSE(fs::exists(dir / "run"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}), 1);
}

TEST(TplanCli, UsageErrorsExit2AndHelpExits0) {
  EXPECT_EQ(test::runCommand(test::tplan("frobnicate")).exit_code, 2);
  EXPECT_EQ(test::runCommand(test::tplan("validate")).exit_code, 2);
  const auto help = test::runCommand(test::tplan("run --help"));
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.out, HasSubstr("--seed"));
}

}  // namespace
}  // namespace tp
