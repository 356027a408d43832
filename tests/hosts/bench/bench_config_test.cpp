#include "bench_config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bench_test_configs.hpp"
#include "expect_input_error.hpp"
#include "test_support.hpp"

namespace tp::bench {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

class BenchConfigTest : public ::testing::Test {
 protected:
  void SetUp() override { registry_.addDirectory(test::pluginDir()); }
  BenchConfig load(const std::string& text) {
    return loadBenchConfig(dir_.write("bench.yaml", text), registry_);
  }
  std::string error(const std::string& text) {
    try {
      load(text);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected an InputError";
    return "";
  }
  test::TempDir dir_;
  PluginRegistry registry_;
};

TEST_F(BenchConfigTest, ShippedBenchConfigsLoadWithTheirRows) {
  const std::string dir = test::sourceDir() + "/configs/bench/";
  const BenchConfig smoke = loadBenchConfig(dir + "smoke.yaml", registry_);
  ASSERT_EQ(smoke.rows.size(), 4u);
  EXPECT_EQ(smoke.rows[2].label, "RRTXstatic (OMPL)");
  EXPECT_EQ(smoke.rows[2].config.global_planner->params.string("planner"), "RRTXstatic");
  EXPECT_EQ(smoke.rows[1].config.local_repairer->type, "dstar_lite_grid8");
  EXPECT_FALSE(smoke.rows[1].config.local_repairer->params.boolean("use_lethal_layer"));
  EXPECT_EQ(smoke.rows[0].config.local_repairer->params.number("horizon_m"), 1.0);
  EXPECT_EQ(smoke.rows[3].config.local_repairer->params.number("horizon_m"), 20.0);
  EXPECT_EQ(smoke.trialCount(), 3u * 3u * 4u);
  EXPECT_DOUBLE_EQ(*smoke.rows[3].paper.success_pct, 93.4);
  const BenchConfig paper = loadBenchConfig(dir + "paper.yaml", registry_);
  EXPECT_EQ(paper.trialCount(), 4000u);
  EXPECT_EQ(paper.maps.cells_x, 1024);
  EXPECT_DOUBLE_EQ(paper.pairs.min_distance_m, 75.0);
  EXPECT_DOUBLE_EQ(paper.maps.density_max, 0.06);
  for (const char* f : {"noise_sweep.yaml", "ablation.yaml", "headings.yaml"})
    EXPECT_NO_THROW(loadBenchConfig(dir + f, registry_)) << f;
}

TEST_F(BenchConfigTest, SweepVariantsMultiplyTheRowsAndApplyTheirOverrides) {
  const BenchConfig b =
      loadBenchConfig(test::sourceDir() + "/configs/bench/ablation.yaml", registry_);
  ASSERT_EQ(b.rows.size(), 5u);
  EXPECT_EQ(b.sweep, "cost_terms");
  EXPECT_EQ(b.rows[0].name, "hybrid@full");
  EXPECT_EQ(b.rows[0].config.cost_terms.size(), 3u);
  ASSERT_EQ(b.rows[1].name, "hybrid@no_soil");
  EXPECT_EQ(b.rows[1].config.cost_terms.size(), 2u);
  for (const PluginSlot& t : b.rows[1].config.cost_terms) EXPECT_NE(t.type, "soil_bekker");
  // The truth keeps the removed term's soil table.
  const ParamValues& world = b.rows[1].config.hostSection("world");
  const PluginSlot& soil = b.rows[0].config.cost_terms[0];
  ASSERT_EQ(soil.type, "soil_bekker");
  EXPECT_EQ(world.string("soil_table"), soil.params.string("table"));
  EXPECT_EQ(world.where("soil_table").file, soil.where.file);
  EXPECT_EQ(b.rows[4].config.cost_terms[0].params.string("estimate"), "mean");
  EXPECT_EQ(b.rows[0].config.cost_terms[0].params.string("estimate"), "ucb");
  const BenchConfig h =
      loadBenchConfig(test::sourceDir() + "/configs/bench/headings.yaml", registry_);
  EXPECT_EQ(h.rows[1].config.primitives->params.integer("heading_bins"), 32);
  const BenchConfig n =
      loadBenchConfig(test::sourceDir() + "/configs/bench/noise_sweep.yaml", registry_);
  ASSERT_EQ(n.rows.size(), 6u);
  EXPECT_DOUBLE_EQ(n.rows[5].config.hostSection("lidar").number("height_noise_sd_m"), 0.05);
}

TEST_F(BenchConfigTest, HashIsStableAndFollowsEverySetting) {
  const BenchConfig a = load(test::tinyBench());
  const BenchConfig b = load(test::tinyBench());
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_THAT(a.hash, MatchesRegex("[0-9a-f]{16}"));
  std::string text = test::tinyBench();
  text.replace(text.find("epsilon: 10"), 11, "epsilon: 9");
  EXPECT_NE(load(text).hash, a.hash);
  text = test::tinyBench();
  text.replace(text.find("seed: 11"), 8, "seed: 12");
  EXPECT_NE(load(text).hash, a.hash);
}

TEST_F(BenchConfigTest, UnknownKeyIsOneErrorWithFileLineColumnAndASuggestion) {
  std::string text = test::tinyBench();
  text.replace(text.find("  count: 1"), 10, "  cuont: 1");
  const std::string e = error(text);
  EXPECT_THAT(e, HasSubstr("bench.yaml:7:3: maps: unknown key 'cuont'; did you mean 'count'?"));
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 0) << e;
}

TEST_F(BenchConfigTest, BadOverrideValuePointsAtTheBenchFile) {
  std::string text = test::tinyBench();
  text.replace(text.find("epsilon: 10"), 11, "epsilon: -1");
  const std::string e = error(text);
  EXPECT_THAT(e, HasSubstr("bench.yaml:30:"));
  EXPECT_THAT(e, HasSubstr("hybrid.epsilon"));
  EXPECT_THAT(e, HasSubstr("[0, 10]"));
}

TEST_F(BenchConfigTest, OverridesRejectWhatTheBenchSetsAndUnknownPluginsAndTerms) {
  std::string text = test::tinyBench();
  text.replace(text.find("      local_repairer: {horizon_m: 1}"), 36,
               "      map: {cells_x: 5}\n      local_repairer: {type: dstar_lite_grid9}\n"
               "      cost_terms: {slop: off}");
  const std::string e = error(text);
  EXPECT_THAT(e, HasSubstr("map.cells_x: set by the bench"));
  EXPECT_THAT(e, HasSubstr("unknown local_repairer type 'dstar_lite_grid9'"));
  EXPECT_THAT(e, HasSubstr("unknown key 'slop'; did you mean 'slope'?"));
}

TEST_F(BenchConfigTest, ReversedRangesAndDuplicateNamesAreErrors) {
  std::string text = test::tinyBench();
  text.replace(text.find("[0.02, 0.04]"), 12, "[0.05, 0.04]");
  text.replace(text.find("max_distance_m: 5"), 17, "max_distance_m: 3");
  text.replace(text.find("name: rrt_star_geom"), 19, "name: hybrid");
  const std::string e = error(text);
  EXPECT_THAT(e, HasSubstr("obstacle_density: [min, max] with min <= max"));
  EXPECT_THAT(e, HasSubstr("max_distance_m: must be >= min_distance_m"));
  EXPECT_THAT(e, HasSubstr("a second planner named 'hybrid'"));
}

// Absurd sizes are refused when the bench is loaded, before a map is built or a trial runs.
TEST_F(BenchConfigTest, AbsurdTrialCountsAndMapSizesAreRefusedWithTheLimit) {
  const std::string many = error(test::tinyBench("", 100000, 100000));
  EXPECT_THAT(many, HasSubstr("100000 x 100000 x "));
  EXPECT_THAT(many, HasSubstr("trials is beyond the limit of 1000000"));
  std::string huge = test::tinyBench();
  huge.replace(huge.find("cells_x: 120"), 12, "cells_x: 32768");
  huge.replace(huge.find("cells_y: 120"), 12, "cells_y: 32768");
  const std::string big = error(huge);
  EXPECT_THAT(big, HasSubstr("maps.cells_x * maps.cells_y = 1073741824 cells is beyond the limit"));
}

TEST_F(BenchConfigTest, MalformedYamlIsASyntaxErrorWithPosition) {
  const std::string e = error("name: x\nmaps: {count: [1\n");
  EXPECT_THAT(e, MatchesRegex(".*bench.yaml:[0-9]+:[0-9]+: YAML syntax error.*"));
}

TEST_F(BenchConfigTest, MissingSectionsAreNamed) {
  const std::string e = error("name: x\n");
  EXPECT_THAT(e, HasSubstr("missing required key 'base'"));
  EXPECT_THAT(e, HasSubstr("missing required section 'planners'"));
}

}  // namespace
}  // namespace tp::bench
