#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "config_test_support.hpp"

namespace tp {
namespace {

using test::configErrors;
using test::TempDir;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

std::string valid() {
  return std::string("vehicle: {include: vehicles/test.yaml}\n") + test::kSmallMap +
         "cost_terms:\n  - type: slope\n    weight: 2.0\n    tau_slope: 0.8\n"
         "start: [1.0, 2.0, 0.5]\ngoal: [10.0, 12.0, 0.0]\n";
}

TEST(PipelineConfig, LoadsAValidConfig) {
  TempDir dir;
  PipelineConfig c;
  ASSERT_EQ(configErrors(dir, valid(), &c), "");
  EXPECT_EQ(c.vehicle.name, "testcar");
  EXPECT_DOUBLE_EQ(c.vehicle.mass_kg, 20.0);
  ASSERT_EQ(c.cost_terms.size(), 1u);
  EXPECT_EQ(c.cost_terms[0].type, "slope");
  EXPECT_DOUBLE_EQ(c.cost_terms[0].weight, 2.0);
  EXPECT_DOUBLE_EQ(c.cost_terms[0].params.number("tau_slope"), 0.8);
  EXPECT_DOUBLE_EQ(c.cost_terms[0].params.number("lethal_slope_rad"), 0.7);  // the default
  ASSERT_TRUE(c.start && c.goal);
  EXPECT_DOUBLE_EQ(c.goal->y, 12.0);
  EXPECT_EQ(c.map.type, "synthetic");
  EXPECT_EQ(c.cost_model.integer("quadrature_order"), 2);
  EXPECT_EQ(c.hybrid.number("epsilon"), 0.02);  // SPEC §3's default when there is no section
}

TEST(PipelineConfig, TheHybridSectionIsValidatedLikeAnyOther) {
  TempDir dir;
  PipelineConfig c;
  ASSERT_EQ(configErrors(dir, valid() + "hybrid: {epsilon: 0.05}\n", &c), "");
  EXPECT_EQ(c.hybrid.number("epsilon"), 0.05);
  EXPECT_THAT(configErrors(dir, valid() + "hybrid: {epsilon: -1, repair_ms: 3}\n"),
              AllOf(HasSubstr("config.yaml:13:19: hybrid.epsilon: -1 is out of range"),
                    HasSubstr("config.yaml:13:23: hybrid: unknown key 'repair_ms'")));
}

TEST(PipelineConfig, UnknownKeyIsReportedWithLineColumnAndSuggestion) {
  TempDir dir;
  const std::string err = configErrors(dir, valid() + "sed: 3\n");
  EXPECT_THAT(err, HasSubstr("config.yaml:13:1: config: unknown key 'sed'; did you mean 'seed'?"));
}

TEST(PipelineConfig, UnknownPluginParameterIsAnError) {
  TempDir dir;
  std::string text = valid();
  text.replace(text.find("tau_slope"), 9, "tau_slop");
  EXPECT_THAT(configErrors(dir, text),
              HasSubstr("config.yaml:10:5: cost_terms[0] (slope): unknown key 'tau_slop'; did you "
                        "mean 'tau_slope'?"));
}

TEST(PipelineConfig, WrongTypeIsReported) {
  TempDir dir;
  std::string text = valid();
  text.replace(text.find("tau_slope: 0.8"), 14, "tau_slope: steep");
  EXPECT_THAT(configErrors(dir, text),
              HasSubstr("config.yaml:10:16: cost_terms[0] (slope).tau_slope: expected a number, "
                        "got 'steep'"));
}

TEST(PipelineConfig, OutOfRangeNamesTheRangeAndUnit) {
  TempDir dir;
  std::string text = valid() + "\n";
  text = "vehicle: {include: vehicles/test.yaml, mass_kg: -3}\n" + text.substr(text.find('\n') + 1);
  EXPECT_THAT(configErrors(dir, text),
              HasSubstr("config.yaml:1:49: vehicle.mass_kg: -3 kg is out of range; allowed "
                        "[0.1, 100000] kg"));
}

TEST(PipelineConfig, IntegerParameterRejectsAFraction) {
  TempDir dir;
  std::string text = valid();
  text.replace(text.find("cells_x: 32"), 11, "cells_x: 3.5");
  EXPECT_THAT(configErrors(dir, text), HasSubstr("cells_x: expected an integer, got '3.5'"));
}

TEST(PipelineConfig, MissingRequiredKeyIsReported) {
  TempDir dir;
  dir.write("vehicles/partial.yaml", "name: x\ndrive: differential\n");
  const std::string err = configErrors(
      dir, "vehicle: {include: vehicles/partial.yaml}\n" + std::string(test::kSmallMap));
  EXPECT_THAT(err, HasSubstr("vehicle: missing required key 'mass_kg' (number, kg: total mass m)"));
  EXPECT_THAT(err, HasSubstr("missing required key 'sinkage_limit'"));
}

TEST(PipelineConfig, MissingSectionsAreReported) {
  TempDir dir;
  const std::string err = configErrors(dir, "seed: 3\n");
  EXPECT_THAT(err, HasSubstr("missing required section 'vehicle'"));
  EXPECT_THAT(err, HasSubstr("missing required section 'map'"));
}

TEST(PipelineConfig, UnknownPluginTypeListsTheKnownOnes) {
  TempDir dir;
  std::string text = valid();
  text.replace(text.find("type: slope"), 11, "type: slop");
  EXPECT_THAT(configErrors(dir, text),
              HasSubstr("config.yaml:8:11: cost_terms[0]: unknown cost_term type 'slop' (known "
                        "cost_term types: attitude, slope, soil_bekker); did you mean 'slope'?"));
}

TEST(PipelineConfig, UnknownGlobalPlannerListsTheKnownPlanners) {
  TempDir dir;
  // The list grows with the plugins built; what matters is that it is there and names ours.
  EXPECT_THAT(
      configErrors(dir, valid() + "global_planner: {type: vd_rrt_str}\n"),
      MatchesRegex(".*unknown global_planner type 'vd_rrt_str' \\(known global_planner "
                   "types: [a-z_, ]*vd_rrt_star[a-z_, ]*\\); did you mean 'vd_rrt_star'\\?.*"));
}

TEST(PipelineConfig, UnknownMapSourceTypeListsTheKnownOnes) {
  TempDir dir;
  std::string text = valid();
  text.replace(text.find("type: synthetic"), 15, "type: synthetc");
  EXPECT_THAT(configErrors(dir, text),
              HasSubstr("map: unknown map source type 'synthetc' (known: "));
  EXPECT_THAT(configErrors(dir, text), HasSubstr("did you mean 'synthetic'?"));
}

TEST(PipelineConfig, SyntaxErrorHasLineAndColumn) {
  TempDir dir;
  const std::string err = configErrors(dir, "seed: 1\nvehicle: {include: [\n");
  EXPECT_THAT(err, HasSubstr("config.yaml:3:1: YAML syntax error"));
}

TEST(PipelineConfig, ThreeMistakesAreAllReportedAtOnce) {
  TempDir dir;
  std::string text = valid();
  text.replace(text.find("weight: 2.0"), 11, "weight: -1");
  text.replace(text.find("tau_slope"), 9, "tau_slpe");
  text += "goal_tolerance: 3\n";
  const std::string err = configErrors(dir, text);
  EXPECT_THAT(err, HasSubstr("config.yaml:9:13: cost_terms[0].weight: -1 is out of range"));
  EXPECT_THAT(err, HasSubstr("config.yaml:10:5: cost_terms[0] (slope): unknown key 'tau_slpe'"));
  EXPECT_THAT(err, HasSubstr("config.yaml:13:1: config: unknown key 'goal_tolerance'"));
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 2) << err;
}

TEST(PipelineConfig, IncludedFileErrorsPointIntoTheIncludedFile) {
  TempDir dir;
  dir.write("vehicles/bad.yaml", std::string(test::kTestVehicle) + "wheel_count: 4\n");
  const std::string err =
      configErrors(dir, "vehicle: {include: vehicles/bad.yaml}\n" + std::string(test::kSmallMap));
  EXPECT_THAT(err, HasSubstr("vehicles/bad.yaml:16:1: vehicle: unknown key 'wheel_count'"));
}

TEST(PipelineConfig, KeysBesideAnIncludeOverrideIt) {
  TempDir dir;
  PipelineConfig c;
  std::string text = valid();
  text.replace(0, text.find('\n'), "vehicle: {include: vehicles/test.yaml, speed_mps: 0.25}");
  ASSERT_EQ(configErrors(dir, text, &c), "");
  EXPECT_DOUBLE_EQ(c.vehicle.speed_mps, 0.25);
  EXPECT_DOUBLE_EQ(c.vehicle.mass_kg, 20.0);
}

TEST(PipelineConfig, IncludeCycleAndMissingIncludeAreReported) {
  TempDir dir;
  dir.write("vehicles/a.yaml", "include: b.yaml\n");
  dir.write("vehicles/b.yaml", "include: a.yaml\n");
  EXPECT_THAT(
      configErrors(dir, "vehicle: {include: vehicles/a.yaml}\n" + std::string(test::kSmallMap)),
      HasSubstr("include cycle"));
  EXPECT_THAT(
      configErrors(dir, "vehicle: {include: vehicles/none.yaml}\n" + std::string(test::kSmallMap)),
      HasSubstr("vehicles/none.yaml: cannot open the file"));
}

TEST(PipelineConfig, DuplicateKeyIsAnError) {
  TempDir dir;
  EXPECT_THAT(configErrors(dir, valid() + "seed: 1\nseed: 2\n"),
              HasSubstr("config.yaml:14:1: duplicate key 'seed' in config (first at"));
}

TEST(PipelineConfig, ChoiceParameterSuggestsTheClosestChoice) {
  TempDir dir;
  std::string text = valid();
  text.replace(0, text.find('\n'), "vehicle: {include: vehicles/test.yaml, drive: diferential}");
  EXPECT_THAT(configErrors(dir, text),
              HasSubstr("vehicle.drive: 'diferential' is not allowed; one of: differential, "
                        "ackermann; did you mean 'differential'?"));
}

TEST(PipelineConfig, AckermannTurningRadiusIsDerivedAndCrossChecked) {
  TempDir dir;
  PipelineConfig c;
  std::string text = valid();
  text.replace(0, text.find('\n'),
               "vehicle: {include: vehicles/test.yaml, drive: ackermann, min_turning_radius_m: 0, "
               "max_steering_angle_rad: 0.5}");
  ASSERT_EQ(configErrors(dir, text, &c), "");
  EXPECT_NEAR(c.vehicle.min_turning_radius_m, 0.3 / std::tan(0.5), 1e-12);
  text.replace(text.find("min_turning_radius_m: 0"), 23, "min_turning_radius_m: 2");
  EXPECT_THAT(configErrors(dir, text), HasSubstr("disagrees with wheelbase_m / tan("));
}

TEST(PipelineConfig, PoseNeedsThreeNumbers) {
  TempDir dir;
  std::string text = valid();
  text.replace(text.find("start: [1.0, 2.0, 0.5]"), 22, "start: [1.0, 2.0]");
  EXPECT_THAT(configErrors(dir, text), HasSubstr("start: expected [x, y, yaw] (m, m, rad), got 2"));
}

}  // namespace
}  // namespace tp
