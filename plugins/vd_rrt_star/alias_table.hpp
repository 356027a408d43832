#pragma once

#include <cstdint>
#include <vector>

namespace tp::rrt {

// Walker/Vose alias table: draws index i with probability w_i / sum(w) in O(1) from two
// uniform numbers. Building is O(n).
class AliasTable {
 public:
  AliasTable() = default;
  explicit AliasTable(const std::vector<double>& weights);

  bool empty() const { return total_ <= 0.0; }
  double total() const { return total_; }
  std::size_t size() const { return prob_.size(); }
  // u1, u2 uniform in [0, 1).
  std::size_t draw(double u1, double u2) const;

 private:
  std::vector<double> prob_;
  std::vector<std::uint32_t> alias_;
  double total_ = 0.0;
};

}  // namespace tp::rrt
