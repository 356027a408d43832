#include "run_view_json.hpp"

#include <gtest/gtest.h>

namespace tp::viewer {
namespace {

Path straight(double x0, double x1, int n) {
  Path p;
  for (int i = 0; i < n; ++i) {
    const double x = x0 + (x1 - x0) * i / (n - 1);
    p.push_back({{x, 1.23456789, 0.0}, x - x0, 0.0, false});
  }
  return p;
}

sim::RunResult run() {
  sim::RunResult r;
  r.outcome = sim::Outcome::collision;
  r.failure = sim::Violation{sim::Outcome::collision, {4.5, 1.25}, "body overlaps an obstacle"};
  r.start = {0, 1, 0};
  r.goal = {10, 1, 0};
  r.repairs = 1;
  // Ticks at 100 Hz: the seed at t = 0 and four control ticks; the repair ran on tick 3 only.
  r.tick_ms["total"] = {120.0, 0.5, 0.25, 7.123456, 0.5};
  r.tick_ms["lidar"] = {3, 1, 1, 1, 1};
  r.tick_ms["repair"] = {6.5};
  r.plans.push_back({0.0, "seeded", "", straight(0, 10, 11), {}, {}});
  r.plans.push_back({0.03, "repaired", "lethal", straight(2, 10, 5), 6.5, 120.0});
  return r;
}

TEST(RunViewJson, EveryPlanWithItsTriggerTickAndLatency) {
  const nlohmann::json j = plansJson(run(), 100.0);
  ASSERT_EQ(j["plans"].size(), 2u);
  const auto& seed = j["plans"][0];
  EXPECT_EQ(seed["action"], "seeded");
  EXPECT_EQ(seed["tick"], 0);
  EXPECT_DOUBLE_EQ(seed["tick_ms"].get<double>(), 120.0);
  EXPECT_DOUBLE_EQ(seed["length_m"].get<double>(), 10.0);
  EXPECT_EQ(seed["path"]["x"].size(), 11u);
  EXPECT_DOUBLE_EQ(seed["path"]["y"][0].get<double>(), 1.235);  // to the millimetre
  EXPECT_FALSE(seed["path"].contains("reverse"));
  const auto& repair = j["plans"][1];
  EXPECT_EQ(repair["trigger"], "lethal");
  EXPECT_EQ(repair["tick"], 3);
  EXPECT_NEAR(repair["tick_ms"].get<double>(), 7.1235, 1e-12);
  EXPECT_DOUBLE_EQ(repair["repair_ms"].get<double>(), 6.5);
  EXPECT_EQ(repair["expansions"], 120.0);
  EXPECT_TRUE(seed["repair_ms"].is_null());
  EXPECT_TRUE(seed["expansions"].is_null());
  EXPECT_EQ(j["outcome"], "collision");
  EXPECT_DOUBLE_EQ(j["failure"]["x"].get<double>(), 4.5);
  EXPECT_EQ(j["failure"]["detail"], "body overlaps an obstacle");
}

TEST(RunViewJson, PerTickSeriesAreSeparatedFromPerCallOnes) {
  const nlohmann::json j = ticksJson(run(), 100.0);
  EXPECT_EQ(j["ticks"], 5);
  EXPECT_DOUBLE_EQ(j["rate_hz"].get<double>(), 100.0);
  EXPECT_TRUE(j["per_tick"].contains("total"));
  EXPECT_TRUE(j["per_tick"].contains("lidar"));
  EXPECT_FALSE(j["per_tick"].contains("repair"));
  ASSERT_TRUE(j["per_call"].contains("repair"));
  EXPECT_DOUBLE_EQ(j["per_call"]["repair"][0].get<double>(), 6.5);
}

TEST(RunViewJson, TickIndexRoundsToTheNearestTick) {
  EXPECT_EQ(tickIndex(0.0, 100.0), 0u);
  EXPECT_EQ(tickIndex(0.029999999, 100.0), 3u);
  EXPECT_EQ(tickIndex(-1.0, 100.0), 0u);
}

}  // namespace
}  // namespace tp::viewer
