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

}  // namespace tp::hosts
