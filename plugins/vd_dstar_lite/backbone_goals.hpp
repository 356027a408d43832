#pragma once

#include <vector>

#include "tp/cost/edge_evaluator.hpp"
#include "tp/motion/state_lattice.hpp"

namespace tp::dstar {

// The backbone as the repair sees it: the samples that are lattice states (the places a detour
// may rejoin it, each a goal of the search) and the backbone's cost-to-go from each of them.
// The cost-to-go is priced by the edge evaluator on the backbone itself: the samples between two
// rejoin nodes become one primitive (one constant-curvature segment per sample step, as the
// samples record it), so it is the same J(e) a lattice edge gets. An inadmissible piece costs
// kBlockedPiece instead, and each node knows where the first blockage after it is: the repair
// makes a node before a blockage inside its window no goal (that is what puts the rejoin
// "beyond the changed region"), while the nodes before a blockage beyond the window stay goals,
// ranked by their J (the hybrid repairs that blockage once it comes within its lookahead).
class BackboneGoals {
 public:
  static constexpr double kBlockedPiece = 1.0e7;  // > any J in a window; keeps ~1e-9 m of J
  static constexpr std::size_t kNone = std::size_t(-1);

  struct Node {
    std::size_t sample = 0;  // index into the backbone
    LatticeState state;
    double cost_to_go = 0.0;  // J from this sample to the end of the backbone
    // The sample where the first blocked piece from here on starts; kNone if there is none.
    std::size_t blocked_at = kNone;
  };

  BackboneGoals() = default;
  // A sample is a node when it lies within 1e-6 m and 1e-6 rad of a lattice state.
  // footprint_reach: cells around a sample that its pricing reads.
  BackboneGoals(Path backbone, const StateLattice& lattice, const EdgeEvaluator& evaluator,
                int footprint_reach);

  const Path& path() const { return backbone_; }
  const std::vector<Node>& nodes() const { return nodes_; }
  // Re-prices the pieces near a changed region; returns the nodes whose cost-to-go changed.
  std::vector<std::size_t> update(const std::vector<CellRegion>& changed);
  // The first node at or after the backbone sample nearest to the pose (nodes().size() if none).
  std::size_t nodeAhead(const Pose2& pose) const;
  std::size_t nearestSample(const Pose2& pose) const;

 private:
  struct Piece {
    std::size_t first = 0, last = 0;  // sample range
    double cost = 0.0;                // kBlockedPiece when blocked
    bool blocked = false;
    CellRegion cells;  // what pricing it reads (samples' cells grown by the footprint)
  };
  void price(Piece& piece) const;
  void sumCostToGo();

  Path backbone_;
  const EdgeEvaluator* evaluator_ = nullptr;
  int reach_ = 0;
  std::vector<Node> nodes_;
  std::vector<Piece> pieces_;  // piece i: node i -> node i + 1; the last one runs to the end
};

}  // namespace tp::dstar
