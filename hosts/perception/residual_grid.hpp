#pragma once

#include <cstdint>
#include <vector>

#include "cell_set.hpp"
#include "tp/map/layer.hpp"

namespace tp::perception {

// The prior's error, learned where the ground was seen and spread smoothly over the gaps
// between (SPEC §6). The LiDAR's rings are sparse at range (about 1 m apart at 10-15 m), so the
// observed ground cells lie scattered among cells that only the coarse prior covers; writing the
// observed heights next to prior ones would make a step of the prior's error (tens of cm on a
// 2 m survey) between neighbouring 0.1 m cells, which the slope term reads as a wall.
//
// Each ground cell adds its residual r = mosaic - prior to the four nodes around it (a lattice
// every `spacing` cells), with bilinear weights w; a node holds sum(w r) / (sum(w) + prior_cells):
// the prior counts as prior_cells observations of zero error, so a node that few cells reach
// moves only part of the way. The correction at a cell is the bilinear interpolation of its
// four nodes: continuous, and exactly 0 beyond one spacing from any ground cell (those cells
// keep the prior bit for bit). A change of one cell touches four nodes; the cells a node's
// change reaches are the (2 spacing - 1)^2 around it.
class ResidualGrid {
 public:
  ResidualGrid(int nx, int ny, int spacing_cells, double prior_cells);

  // What cell `c` contributes from now on: residual `r`, or NaN for nothing.
  void set(CellIndex c, float r);
  // The correction to add to the prior at `c`; 0 (exactly) where no node around has data.
  float at(CellIndex c) const;
  // Adds to `cells` every cell reached by a node whose value moved by more than `epsilon` since
  // it was last taken, and takes those values.
  void takeMoved(double epsilon, CellSet& cells);

 private:
  struct Node {
    double weighted = 0.0;  // sum of w r
    double weight = 0.0;    // sum of w
    float taken = 0.0f;     // the value cells were last told about
    bool dirty = false;
  };
  void add(CellIndex c, double r, double sign);
  float value(const Node& n) const { return float(n.weighted / (n.weight + prior_cells_)); }
  Node& node(int i, int j) { return nodes_[std::size_t(j) * std::size_t(nodes_x_) + i]; }
  const Node& node(int i, int j) const {
    return nodes_[std::size_t(j) * std::size_t(nodes_x_) + i];
  }

  int nx_, ny_, spacing_;
  double prior_cells_;
  int nodes_x_, nodes_y_;
  std::vector<Node> nodes_;
  FloatLayer contributed_;           // what each cell adds now (NaN: nothing)
  std::vector<std::int32_t> dirty_;  // node indices, in first-marked order
};

}  // namespace tp::perception
