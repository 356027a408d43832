#include "backbone_goals.hpp"

#include "tp/motion/path_on_lattice.hpp"

#include <algorithm>
#include <cmath>

namespace tp::dstar {

BackboneGoals::BackboneGoals(Path backbone, const StateLattice& lattice,
                             const EdgeEvaluator& evaluator, int footprint_reach)
    : backbone_(std::move(backbone)), evaluator_(&evaluator), reach_(footprint_reach) {
  for (std::size_t i = 0; i < backbone_.size(); ++i) {
    const Pose2& q = backbone_[i].pose;
    const LatticeState s = lattice.nearestState(q);
    if (!posesMeet(q, lattice.pose(s))) continue;
    if (!nodes_.empty() && nodes_.back().state == s) continue;  // a repeated sample
    nodes_.push_back({i, s, 0.0});
  }
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    Piece piece;
    piece.first = nodes_[k].sample;
    piece.last = k + 1 < nodes_.size() ? nodes_[k + 1].sample : backbone_.size() - 1;
    price(piece);
    pieces_.push_back(piece);
  }
  sumCostToGo();
}

void BackboneGoals::price(Piece& piece) const {
  Primitive motion{backbone_[piece.first].pose, "backbone", {}, 0.0};
  const GridGeometry& g = evaluator_->map().geometry();
  CellRegion cells;
  for (std::size_t i = piece.first; i <= piece.last; ++i) {
    cells = cells.united(CellRegion::cell(g.cellAtUnchecked(backbone_[i].pose.position())));
    if (i == piece.last) break;
    const PathSample& a = backbone_[i];
    const double ds = backbone_[i + 1].s - a.s, len = a.reverse ? -ds : ds;
    const char type = a.curvature > 0 ? 'L' : a.curvature < 0 ? 'R' : 'S';
    auto& segs = motion.segments;
    // Consecutive steps of one segment are merged: fewer cell-crossing computations, same J.
    if (!segs.empty() && segs.back().curvature == a.curvature &&
        (segs.back().length < 0) == (len < 0))
      segs.back().length += len;
    else
      segs.push_back({type, a.curvature, len});
  }
  piece.cells = cells.grown(reach_ + 2);
  const double cost = motion.segments.empty() ? 0.0 : evaluator_->evaluate(motion).cost;
  piece.blocked = !(cost < INFINITY);
  piece.cost = piece.blocked ? kBlockedPiece : cost;
}

void BackboneGoals::sumCostToGo() {
  double sum = 0.0;
  std::size_t blocked_at = kNone;
  for (std::size_t k = nodes_.size(); k-- > 0;) {
    sum += pieces_[k].cost;
    if (pieces_[k].blocked) blocked_at = pieces_[k].first;
    nodes_[k].cost_to_go = sum;
    nodes_[k].blocked_at = blocked_at;
  }
}

std::vector<std::size_t> BackboneGoals::update(const std::vector<CellRegion>& changed) {
  bool any = false;
  for (Piece& piece : pieces_)
    for (const CellRegion& r : changed)
      if (!piece.cells.intersected(r).empty()) {
        price(piece);
        any = true;
        break;
      }
  std::vector<std::size_t> moved;
  if (!any) return moved;
  std::vector<double> before;
  for (const Node& n : nodes_) before.push_back(n.cost_to_go);
  sumCostToGo();
  for (std::size_t k = 0; k < nodes_.size(); ++k)
    if (nodes_[k].cost_to_go != before[k]) moved.push_back(k);
  return moved;
}

std::size_t BackboneGoals::nearestSample(const Pose2& pose) const {
  return tp::nearestSample(backbone_, pose);
}

std::size_t BackboneGoals::nodeAhead(const Pose2& pose) const {
  const std::size_t j = nearestSample(pose);
  auto it = std::lower_bound(nodes_.begin(), nodes_.end(), j,
                             [](const Node& n, std::size_t s) { return n.sample < s; });
  return std::size_t(it - nodes_.begin());
}

}  // namespace tp::dstar
