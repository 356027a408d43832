#include "alias_table.hpp"

namespace tp::rrt {

AliasTable::AliasTable(const std::vector<double>& w) : prob_(w.size(), 0.0), alias_(w.size(), 0) {
  for (double x : w) total_ += x;
  if (total_ <= 0.0) return;
  const double n = double(w.size());
  std::vector<double> scaled(w.size());
  std::vector<std::uint32_t> small, large;
  for (std::size_t i = 0; i < w.size(); ++i) {
    scaled[i] = w[i] * n / total_;
    (scaled[i] < 1.0 ? small : large).push_back(std::uint32_t(i));
  }
  while (!small.empty() && !large.empty()) {
    const std::uint32_t s = small.back(), l = large.back();
    small.pop_back();
    prob_[s] = scaled[s];
    alias_[s] = l;
    scaled[l] -= 1.0 - scaled[s];
    if (scaled[l] < 1.0) {
      large.pop_back();
      small.push_back(l);
    }
  }
  // What is left has probability 1 up to rounding.
  for (auto i : large) prob_[i] = 1.0;
  for (auto i : small) prob_[i] = 1.0;
}

std::size_t AliasTable::draw(double u1, double u2) const {
  const std::size_t i = std::min(prob_.size() - 1, std::size_t(u1 * double(prob_.size())));
  return u2 < prob_[i] ? i : alias_[i];
}

}  // namespace tp::rrt
