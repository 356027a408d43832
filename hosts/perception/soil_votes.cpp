#include "soil_votes.hpp"

#include <algorithm>
#include <limits>

namespace tp::perception {

SoilVotes::SoilVotes(std::size_t cells, int labels, int prior_votes)
    : labels_(labels),
      prior_votes_(prior_votes),  // at most 30000 (the schema): far from the counts' limit
      counts_(cells * std::size_t(labels), 0),
      seeded_(cells, 0) {}

std::int32_t SoilVotes::vote(std::size_t cell, std::int32_t label, std::int32_t current) {
  std::uint16_t* counts = countsOf(cell);
  const bool known = current >= 0 && current < labels_;
  if (!seeded_[cell]) {
    seeded_[cell] = 1;
    if (known) counts[current] = std::uint16_t(prior_votes_);
  }
  // Halving every count before one saturates keeps the majority (up to rounding ties).
  if (counts[label] == std::numeric_limits<std::uint16_t>::max())
    for (int l = 0; l < labels_; ++l) counts[l] = std::uint16_t(counts[l] / 2);
  ++counts[label];

  const std::uint16_t best = *std::max_element(counts, counts + labels_);
  if (known && counts[current] == best) return current;
  return std::int32_t(std::find(counts, counts + labels_, best) - counts);
}

}  // namespace tp::perception
