#pragma once

#include <string>

namespace tp::test {

// A bench file whose paths point into the source tree, for tests that write it into a TempDir.
// `extra` is appended (e.g. a sweep:). Two small maps' worth of trials: 1 map x 2 pairs x the
// hybrid and the geometric RRT* (replanned on blockage), budgets cut so that a trial takes
// a second or two in Release.
std::string tinyBench(const std::string& extra = "", int maps = 1, int pairs = 2,
                      double time_limit_s = 300);

}  // namespace tp::test
