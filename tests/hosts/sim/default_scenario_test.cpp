// The embedded default scenario (configs/default.yaml, README command 1): the Jackal drives a
// 102 m x 102 m generated world from a coarse prior, mapping it with the emulated LiDAR, with
// the paper's hybrid. Issue 7: "the default scenario reaches its goal".
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "simulation.hpp"
#include "test_support.hpp"

namespace tp::sim {
namespace {

// The scenario as shipped, but with the wall clock out of the outcome: the slices of a repair
// and the re-seeds end on their iteration budgets (as they do on an idle machine), and the
// judge's 30 s planning limit, a wall-time figure, is not applied. The sanitizer build is ten
// times slower; a loaded CI machine must see the same trial. Planning time is measured in the
// benchmarks (docs/performance.md), not here.
std::string defaultScenarioText() {
  const std::string configs = test::sourceDir() + "/configs/";
  YAML::Node c = YAML::LoadFile(configs + "default.yaml");
  // Its relative paths, from where the copy is written.
  c["vehicle"]["include"] = configs + c["vehicle"]["include"].as<std::string>();
  for (YAML::Node term : c["cost_terms"])
    if (term["table"]) term["table"] = configs + term["table"].as<std::string>();
  c["hybrid"]["repair_slice_s"] = 60.0;
  c["hybrid"]["repair_time_s"] = 60.0;
  c["hybrid"]["reseed_time_s"] = 600.0;
  c["judge"]["planning_time_limit_s"] = 1e5;
  YAML::Emitter out;
  out << c;
  return out.c_str();
}

TEST(DefaultScenario, TheJackalReachesItsGoalOverTerrainItMapsAsItDrives) {
  test::TempDir dir;
  PluginRegistry registry;
  registry.addDirectory(test::pluginDir());
  const PipelineConfig c =
      loadPipelineConfig(dir.write("default.yaml", defaultScenarioText()), registry, simSections());
  // The shipped iteration budgets are kept.
  ASSERT_EQ(c.hybrid.integer("repair_slice_iterations"), 384);
  ASSERT_EQ(c.hybrid.integer("reseed_iterations"), 15000);
  ASSERT_TRUE(c.start && c.goal);
  const Simulation sim(c, registry);
  const RunResult r = sim.run(*c.start, *c.goal, c.seed);
  ASSERT_EQ(r.outcome, Outcome::success) << r.reason;
  ASSERT_TRUE(r.feasible);
  ASSERT_TRUE(r.path_cost && r.oracle_cost);
  const double straight = (c.goal->position() - c.start->position()).norm();
  EXPECT_GT(r.path_length_m, straight - 0.5);
  EXPECT_LT(r.path_length_m, 1.3 * straight);
  // Driven on the TRUE map, against the oracle's optimum on it (snapping: < 1 of J).
  EXPECT_GT(*r.path_cost, *r.oracle_cost - 1.0);
  EXPECT_LT(*r.path_cost, 1.15 * *r.oracle_cost);
  EXPECT_GE(r.repairs, 1);  // the prior hides half the obstacles: it had to repair
}

}  // namespace
}  // namespace tp::sim
