#pragma once

#include <vector>

#include "tp/cost/vehicle_footprint.hpp"
#include "tp/map/grid_geometry.hpp"
#include "tp/motion/state_lattice.hpp"

namespace tp::dstar {

// The reverse index of OnMapUpdate (paper Algorithm 2): for each lattice primitive, the map
// cells its conservative footprint sweeps, relative to the cell of the state it starts from.
// Built from the primitive sampler and the evaluator's footprint table (same vehicle, map
// resolution and heading bins), so every cell J(e) or the admissibility check of an edge reads
// is in it; grown by one cell for the bilinear reads of pose terms and the cell-boundary cases
// (by two when the lattice is not an integer multiple of the map grid, since the state's phase
// in its cell then varies). A summed-area table per primitive answers "does this sweep meet this
// rectangle" in O(1).
class LatticeSweepIndex {
 public:
  LatticeSweepIndex() = default;
  LatticeSweepIndex(const StateLattice& lattice, const GridGeometry& geometry,
                    const FootprintTable& footprint);

  // Calls f(ix, iy, primitive) for every edge (state (ix, iy, primitive.start_heading),
  // primitive) whose sweep meets `region`; each edge once per call.
  template <class F>
  void forEachEdgeTouching(const CellRegion& region, F&& f) const;

  // The offsets of one primitive's sweep (tests use it to check coverage).
  bool sweeps(const LatticePrimitive& p, int dx, int dy) const;
  std::size_t entries() const;  // total cells over all primitives
  // The farthest any sweep reaches from its start cell, in cells (Chebyshev).
  int reach() const;

 private:
  struct Sweep {
    int x0 = 0, y0 = 0, w = 0, h = 0;                     // bounding box of the offsets
    std::vector<int> sat;                                 // (w + 1) x (h + 1) summed-area table
    int count(int ax0, int ay0, int ax1, int ay1) const;  // cells in [ax0, ax1) x [ay0, ay1)
  };
  Sweep build(const LatticePrimitive& p, const FootprintTable& footprint, int margin) const;
  CellIndex startCell(int ix, int iy) const;
  // Lattice indices whose start cell lies in [c0, c1] along one axis.
  void latticeRange(int c0, int c1, double origin, int& i0, int& i1) const;

  const StateLattice* lattice_ = nullptr;
  GridGeometry geometry_;
  std::vector<Sweep> sweeps_;  // parallel to lattice.primitives()
};

template <class F>
void LatticeSweepIndex::forEachEdgeTouching(const CellRegion& region, F&& f) const {
  if (region.empty()) return;
  const auto& prims = lattice_->primitives();
  for (std::size_t k = 0; k < prims.size(); ++k) {
    const Sweep& s = sweeps_[k];
    int ix0, ix1, iy0, iy1;
    latticeRange(region.ix0 - (s.x0 + s.w - 1), region.ix1 - 1 - s.x0, geometry_.origin().x(), ix0,
                 ix1);
    latticeRange(region.iy0 - (s.y0 + s.h - 1), region.iy1 - 1 - s.y0, geometry_.origin().y(), iy0,
                 iy1);
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix) {
        const CellIndex c = startCell(ix, iy);
        if (s.count(region.ix0 - c.ix, region.iy0 - c.iy, region.ix1 - c.ix, region.iy1 - c.iy) > 0)
          f(ix, iy, prims[k]);
      }
  }
}

}  // namespace tp::dstar
