#include "sample_stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tp::hosts {

SampleStats sampleStats(std::vector<double> v) {
  SampleStats s;
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto rank = [&](double p) { return v[std::size_t(std::ceil(p * double(v.size()))) - 1]; };
  s.p50 = rank(0.5);
  s.p99 = rank(0.99);
  s.max = v.back();
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  return s;
}

}  // namespace tp::hosts
