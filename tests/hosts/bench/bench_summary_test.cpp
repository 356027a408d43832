#include "bench_summary.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "summary_markdown.hpp"
#include "synthetic_rows.hpp"

namespace tp::bench {
namespace {

using ::testing::HasSubstr;

TEST(Moments, SampleStandardDeviation) {
  const Moments m = moments({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_DOUBLE_EQ(m.mean, 5.0);
  EXPECT_DOUBLE_EQ(m.sd, std::sqrt(32.0 / 7.0));  // sum of squares 32, n - 1 = 7
  EXPECT_EQ(m.n, 8u);
  EXPECT_DOUBLE_EQ(moments({3}).sd, 0.0);
  EXPECT_EQ(moments({}).n, 0u);
}

// Every number checked against the hand computation in synthetic_rows.cpp's comments.
TEST(PlannerSummaries, MatchHandComputedValues) {
  const auto s = plannerSummaries(test::syntheticMeta(), test::syntheticRows());
  ASSERT_EQ(s.size(), 2u);
  const auto& a = s[0];
  EXPECT_EQ(a["name"], "a");
  EXPECT_EQ(a["trials"], 3);
  EXPECT_EQ(a["successes"], 1);
  EXPECT_NEAR(a["success_pct"].get<double>(), 100.0 / 3.0, 1e-12);
  // a's trials: pair 0 feasible, pair 1 feasible, pair 2 (crashed) takes b's verdict: feasible.
  EXPECT_EQ(a["feasible_trials"], 3);
  EXPECT_NEAR(a["success_feasible_pct"].get<double>(), 100.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(a["path_length_m"]["mean"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(a["path_length_m"]["sd"].get<double>(), 0.0);
  // CPU over the trials that ran (the crash did not): 2 and 6.
  EXPECT_DOUBLE_EQ(a["cpu_ms"]["mean"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(a["cpu_ms"]["sd"].get<double>(), std::sqrt(8.0));
  EXPECT_EQ(a["cpu_ms"]["n"], 2);
  EXPECT_EQ(a["repair_ms"]["p50"], 1.0);  // {1, 3}: rank ceil(1) = 1
  EXPECT_EQ(a["repair_ms"]["p99"], 3.0);
  EXPECT_DOUBLE_EQ(a["cost_ratio"]["mean"].get<double>(), 1.2);
  EXPECT_DOUBLE_EQ(a["cost_ratio"]["p95"].get<double>(), 1.2);
  EXPECT_EQ(a["failures"], (nlohmann::json{{"collision", 1}, {"crash", 1}}));
  // Control ticks after the seed's: 9 + 4; total 20 + 10 ms over them; fusion 5 ms.
  EXPECT_EQ(a["ticks"], 13);
  EXPECT_DOUBLE_EQ(a["tick_ms"]["total"].get<double>(), 30.0 / 13.0);
  EXPECT_DOUBLE_EQ(a["tick_ms"]["fusion"].get<double>(), 5.0 / 13.0);
  EXPECT_DOUBLE_EQ(a["paper"]["success_pct"].get<double>(), 64.7);

  const auto& b = s[1];
  EXPECT_EQ(b["trials"], 3);
  EXPECT_NEAR(b["success_pct"].get<double>(), 200.0 / 3.0, 1e-12);
  EXPECT_EQ(b["feasible_trials"], 2);  // pair 1 is infeasible
  EXPECT_DOUBLE_EQ(b["success_feasible_pct"].get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(b["path_length_m"]["mean"].get<double>(), 17.0);
  EXPECT_DOUBLE_EQ(b["path_length_m"]["sd"].get<double>(), std::sqrt(18.0));
  EXPECT_DOUBLE_EQ(b["cpu_ms"]["mean"].get<double>(), 22.0 / 3.0);
  EXPECT_DOUBLE_EQ(b["cpu_ms"]["sd"].get<double>(),
                   std::sqrt(((4 - 22.0 / 3) * (4 - 22.0 / 3) + (8 - 22.0 / 3) * (8 - 22.0 / 3) +
                              (10 - 22.0 / 3) * (10 - 22.0 / 3)) /
                             2.0));
  EXPECT_EQ(b["repair_ms"]["p50"], 2.0);
  EXPECT_DOUBLE_EQ(b["cost_ratio"]["mean"].get<double>(), (1.25 + 1.1) / 2.0);
  EXPECT_DOUBLE_EQ(b["cost_ratio"]["p95"].get<double>(), 1.25);
  EXPECT_EQ(b["failures"], (nlohmann::json{{"planner_failed", 1}}));
  EXPECT_TRUE(b["paper"].empty());
}

TEST(WithoutRunSpecific, RemovesMeasuredKeysAtEveryDepth) {
  const nlohmann::json j = {{"run", {{"date", "x"}}},
                            {"planners", {{{"name", "a"}, {"cpu_ms", 1}, {"tick_ms", {}}}}},
                            {"trials", 3}};
  const auto k = withoutRunSpecific(j, runSpecificSummaryFields());
  EXPECT_EQ(k, (nlohmann::json{{"planners", {{{"name", "a"}}}}, {"trials", 3}}));
}

TEST(SummaryMarkdown, TableIIHasOursBesideThePapersAndTableIII) {
  const auto meta = test::syntheticMeta();
  const auto md = summaryMarkdown(benchSummary(meta, {}, test::syntheticRows()));
  EXPECT_THAT(md, HasSubstr("## Table II"));
  // Planner A: 33.3 % ours beside the paper's 64.7 %, its CPU 4.0 ± 2.8 beside 47.2 ± 9.1.
  EXPECT_THAT(md, HasSubstr("| Planner A | 3 | 33.3 | 64.7 | 33.3 (3) | 10.0 ± 0.0 | – | "
                            "4.0 ± 2.8 | 47.2 ± 9.1 |"));
  EXPECT_THAT(md, HasSubstr("## Table III"));
  // A: 30 ms over 13 ticks; B: 41 ms over 9 + 0 + 9 ticks.
  EXPECT_THAT(md, HasSubstr("| **Total**, the planner's tick (`total`) | 3.25 | 2.31 | 2.28 |"));
  EXPECT_THAT(md, HasSubstr("| Planner B | 0 | 0 | 1 |"));  // failures: collision crash pf
}

}  // namespace
}  // namespace tp::bench
