#pragma once

#include <vector>

namespace tp::hosts {

// Order statistics of a sample (timings of a benchmark), nearest-rank percentiles: p99 of 20
// values is the largest, never an interpolation between two runs.
struct SampleStats {
  double p50 = 0.0, p99 = 0.0, max = 0.0, mean = 0.0;
  std::size_t count = 0;
};

SampleStats sampleStats(std::vector<double> values);

// The nearest-rank p-quantile (0 < p <= 1) of `values`; NaN when there are none.
double nearestRank(std::vector<double> values, double p);

}  // namespace tp::hosts
