#include "sample_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace tp::hosts {

namespace {

// v sorted and not empty.
double rankOfSorted(const std::vector<double>& v, double p) {
  const auto rank = std::size_t(std::ceil(p * double(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

}  // namespace

double nearestRank(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  return rankOfSorted(v, p);
}

SampleStats sampleStats(std::vector<double> v) {
  SampleStats s;
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.p50 = rankOfSorted(v, 0.5);
  s.p99 = rankOfSorted(v, 0.99);
  s.max = v.back();
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  return s;
}

}  // namespace tp::hosts
