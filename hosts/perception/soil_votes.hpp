#pragma once

#include <cstdint>
#include <vector>

namespace tp::perception {

// Fuses noisy soil-label observations per cell by majority vote (SPEC §6: labels are observed
// with a confusion rate; the simulator emulates the confusion, this only fuses). The prior
// label counts as `prior_votes` observations, so with the default of 1 a single confused
// observation ties with the prior and does not flip it. Ties keep the label the cell has; else
// the lowest tied label wins, which keeps the result independent of observation order.
class SoilVotes {
 public:
  SoilVotes(std::size_t cells, int labels, int prior_votes);

  int labels() const { return labels_; }
  // Adds one observation of `label` (in [0, labels)) at `cell`, whose label in the belief is
  // `current` (kUnknownLabel or in range), and returns the label the cell should now have.
  std::int32_t vote(std::size_t cell, std::int32_t label, std::int32_t current);

 private:
  std::uint16_t* countsOf(std::size_t cell) { return counts_.data() + cell * std::size_t(labels_); }

  int labels_;
  int prior_votes_;
  std::vector<std::uint16_t> counts_;  // cells x labels
  std::vector<std::uint8_t> seeded_;   // the prior has been counted
};

}  // namespace tp::perception
