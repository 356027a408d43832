#pragma once

#include <vector>

#include "bench_meta.hpp"
#include "trial_row.hpp"

namespace tp::test {

// A hand-made bench of 2 rows ("a", "b") on 1 map x 3 pairs, and a row for each of its 6
// trials, with values whose statistics are worked out by hand in bench_summary_test.cpp.
bench::BenchMeta syntheticMeta();
std::vector<bench::TrialRow> syntheticRows();

}  // namespace tp::test
