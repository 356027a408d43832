#include "sim_log_fixture.hpp"

#include <gtest/gtest.h>

#include <regex>

#include "simulation.hpp"
#include "test_support.hpp"

namespace tp::test {

std::string boulderScenario() {
  return tp::test::smallJackalScenario("0.3", "{oracle: false, initial_scans: 4}") +
         "prior: {obstacle_fraction: 0.0}\nlidar: {max_range_m: 8}\n"
         "mapping: {max_range_m: 8, clearing_range_m: 8}\n";
}

void recordBoulderRun(const test::Loaded& l, const std::filesystem::path& log_dir) {
  const TerrainMap truth = test::truthWithBoulder(l.config);
  const sim::Simulation sim(l.config, l.registry, truth);
  sim::RunOptions options;
  options.record_dir = log_dir;
  const sim::RunResult live = sim.run(*l.config.start, *l.config.goal, 3, options);
  ASSERT_EQ(live.outcome, sim::Outcome::success) << live.reason;
  ASSERT_GE(live.repairs + live.reseeds, 1);
}

std::string withPriorAndRos(const std::string& scenario, const std::filesystem::path& prior,
                            const std::string& ros) {
  const std::string map = "map: {type: native, file: " + prior.string() + "}\n";
  return std::regex_replace(scenario, std::regex("map: \\{type: synthetic[^\n]*\n"), map) +
         "ros: {" + ros + "}\n";
}

}  // namespace tp::test
