#pragma once

// Runs a reference implementation that may abort the process (Debian's OMPL 1.5.2 is built
// with assertions on, and its Dubins / Reeds-Shepp code aborts on some tangent-aligned pairs)
// in forked children, so that the test process survives and learns which pairs it could not
// answer.

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

namespace tp::test {

// One reference answer: up to 8 numbers (length, word index, segment lengths, ...).
using OracleAnswer = std::array<double, 8>;

struct OracleAnswers {
  std::vector<OracleAnswer> values;  // in input order; meaningful where answered[i]
  std::vector<bool> answered;
  std::vector<std::size_t> aborted;  // the inputs the reference died on
  int children = 0;                  // processes it took
};

// Calls compute(i) for i in [0, n) in a child process that streams its answers through a
// pipe, `batch` at a time. When a child dies, everything it sent is kept; the unfinished batch
// is replayed by a child that sends each answer at once, which dies on exactly the offending
// input; that input is recorded as aborted and a new child goes on from the next one.
// Deterministic as long as compute is.
OracleAnswers askInChildren(std::size_t n, const std::function<OracleAnswer(std::size_t)>& compute,
                            std::size_t batch = 2048);

}  // namespace tp::test
