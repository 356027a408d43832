#pragma once

#include <vector>

#include "alias_table.hpp"
#include "tp/map/terrain_map.hpp"

namespace tp::rrt {

// Roulette sampling of cells with weight 1 / (1 + c_total) (0 for lethal cells), paper
// Algorithm 1. Two levels of alias tables, over blocks of cells and within each block, so a
// map change rebuilds only the blocks it touches plus the small top table.
class TerrainSampler {
 public:
  static constexpr int kBlock = 32;

  TerrainSampler() = default;
  TerrainSampler(const FloatLayer& c_total, const FloatLayer& lethal);
  // Rebuilds the blocks that intersect `changed`.
  void update(const FloatLayer& c_total, const FloatLayer& lethal, const CellRegion& changed);
  // The same in two steps: note what changed now (cheap, every map delivery), rebuild when
  // the next plan needs to draw. A block touched by many deliveries is rebuilt once, and
  // the tables are the same as if each delivery had rebuilt them.
  void markChanged(const CellRegion& changed);
  void refresh(const FloatLayer& c_total, const FloatLayer& lethal);

  bool empty() const { return top_.empty(); }
  // u1..u3 uniform in [0, 1).
  CellIndex draw(double u1, double u2, double u3, double u4) const;

 private:
  void buildBlock(const FloatLayer& c_total, const FloatLayer& lethal, int bx, int by);
  void buildTop();

  int nx_ = 0, ny_ = 0, bnx_ = 0, bny_ = 0;
  std::vector<AliasTable> blocks_;
  std::vector<char> stale_;  // per block: changed since it was built
  bool any_stale_ = false;
  AliasTable top_;
};

}  // namespace tp::rrt
