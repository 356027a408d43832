// hosts/common/sample_stats: the one percentile definition every report and benchmark uses.
#include "sample_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace tp::hosts {
namespace {

std::vector<double> twentyDown() {
  std::vector<double> v;
  for (int i = 20; i >= 1; --i) v.push_back(i);  // unsorted on purpose
  return v;
}

TEST(NearestRank, IsAnElementOfTheSampleNeverAnInterpolation) {
  const std::vector<double> v = twentyDown();
  EXPECT_EQ(nearestRank(v, 0.5), 10.0);
  EXPECT_EQ(nearestRank(v, 0.9), 18.0);
  EXPECT_EQ(nearestRank(v, 0.95), 19.0);
  EXPECT_EQ(nearestRank(v, 0.99), 20.0);
  EXPECT_EQ(nearestRank(v, 1.0), 20.0);
  EXPECT_EQ(nearestRank(v, 0.01), 1.0);
  EXPECT_EQ(nearestRank({7}, 0.99), 7.0);
  EXPECT_EQ(nearestRank({3, 1}, 0.5), 1.0);
  EXPECT_TRUE(std::isnan(nearestRank({}, 0.5)));
}

TEST(SampleStats, AgreeWithNearestRankAndTheMean) {
  const std::vector<double> v = twentyDown();
  const SampleStats s = sampleStats(v);
  EXPECT_EQ(s.count, 20u);
  EXPECT_EQ(s.p50, nearestRank(v, 0.5));
  EXPECT_EQ(s.p99, nearestRank(v, 0.99));
  EXPECT_EQ(s.max, 20.0);
  EXPECT_DOUBLE_EQ(s.mean, 10.5);
  EXPECT_EQ(sampleStats({}).count, 0u);
}

}  // namespace
}  // namespace tp::hosts
