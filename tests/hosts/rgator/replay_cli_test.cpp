// `tplan replay` end to end: a run recorded by `tplan run --record` replays through the CLI
// to the run's repairs and re-seeds, and writes a complete output directory.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "replay_fixtures.hpp"
#include "test_support.hpp"

namespace tp::rgator {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The simulator tests' 30 m x 16 m world of loam (replay_fixtures.hpp).
fs::path smallScenario(const tp::test::TempDir& dir) {
  return dir.write("world.yaml", test::worldConfig());
}

TEST(ReplayCli, ReplaysARecordedRunToItsRepairsAndWritesItsOutputs) {
  tp::test::TempDir dir;
  const fs::path config = smallScenario(dir);
  const auto run = tp::test::runCommand(
      test::tplan("run " + config.string() + " --quiet --record " + (dir / "log").string()));
  ASSERT_EQ(run.exit_code, 0) << run.err << run.out;
  const auto live = nlohmann::json::parse(run.out);
  const fs::path out = dir / "replay";
  const auto r =
      tp::test::runCommand(test::tplan("replay " + (dir / "log").string() + " --config " +
                                       config.string() + " --out " + out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_EQ(summary, nlohmann::json::parse(r.out));
  EXPECT_EQ(summary["outcome"], "completed");
  EXPECT_EQ(summary["repairs"], live["repairs"]);
  EXPECT_EQ(summary["reseeds"], live["reseeds"]);
  EXPECT_EQ(summary["repair_failures"], live["repair_failures"]);
  EXPECT_EQ(summary["prior"], "log");
  EXPECT_EQ(summary["log"]["format"], "native");
  // The poses the ticks used are the driven ones but the last (logged after the final tick).
  EXPECT_NEAR(summary["path_length_m"].get<double>(), live["path_length_m"].get<double>(), 0.05);
  for (const char* key : {"p50", "p99", "max"}) EXPECT_TRUE(summary["tick_ms"].contains(key));
  for (const char* module : {"fusion", "mapping"})
    EXPECT_TRUE(summary["tick_ms"]["modules"].contains(module)) << module;
  EXPECT_GT(summary["clouds"]["integrated"].get<int>(), 10);
  EXPECT_EQ(summary["faults"]["stale_stops"], 0);
  const auto plans = nlohmann::json::parse(std::ifstream(out / "plans.json"));
  EXPECT_EQ(plans.size(), summary["plans"].get<std::size_t>());
  EXPECT_EQ(plans.at(0)["action"], "seeded");
  for (const char* file : {"ticks.csv", "plans.png", "prior_elevation.png", "mapped_elevation.png"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
}

TEST(ReplayCli, BadInputExits2WithTheFileNamed) {
  tp::test::TempDir dir;
  const fs::path config = smallScenario(dir);
  const auto missing = tp::test::runCommand(
      test::tplan("replay " + (dir / "nothing").string() + " --config " + config.string()));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr((dir / "nothing").string()));
  const fs::path bad = dir.write("m.yaml", "format: something-else\n");
  const auto foreign =
      tp::test::runCommand(test::tplan("replay " + bad.string() + " --config " + config.string()));
  EXPECT_EQ(foreign.exit_code, 2);
  EXPECT_THAT(foreign.err, HasSubstr("not a replay manifest"));
  const fs::path bad_replay = dir.write(
      "bad_replay.yaml", "include: " + config.string() + "\nreplay: {stale_cloud_timeout_s: -1}\n");
  const auto range = tp::test::runCommand(
      test::tplan("replay " + bad.string() + " --config " + bad_replay.string()));
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_THAT(range.err, HasSubstr("stale_cloud_timeout_s"));
}

}  // namespace
}  // namespace tp::rgator
