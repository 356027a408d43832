#include "tp/cost/edge_evaluator.hpp"

#include <algorithm>
#include <cmath>

#include "tp/cost/gauss_legendre.hpp"
#include "tp/geometry/arc_motion.hpp"
#include "tp/geometry/grid_crossings.hpp"

namespace tp {

EdgeEvaluator::EdgeEvaluator(const TerrainMap& map, const CostModel& model, const Vehicle& v,
                             EdgeEvaluatorParams params)
    : map_(&map), model_(&model), params_(params), unknown_cost_(model.fusion().unknown_cost) {
  const double res = map.geometry().resolution();
  if (params_.sample_step <= 0.0) params_.sample_step = 0.5 * res;
  footprint_ = FootprintTable(v.footprint_length_m, v.footprint_width_m, res);
  body_ = BodyCollisionChecker(v.footprint_length_m, v.footprint_width_m, map.geometry());
  auto [x, w] = gaussLegendre(params_.quadrature_order);
  for (std::size_t i = 0; i < x.size(); ++i) {
    gl_nodes_.push_back(0.5 * (x[i] + 1.0));
    gl_weights_.push_back(0.5 * w[i]);
  }
  onMapChanged({{kLethalLayer, map.geometry().full()}});
}

void EdgeEvaluator::onMapChanged(const std::map<std::string, CellRegion>& changed) {
  // Layers may have been created since the last call; the pointers stay valid until removal.
  raster_.clear();
  pose_terms_.clear();
  for (const CostTermInstance* t : model_->rasterTerms()) {
    const std::string& layer = t->term->layers().cost;
    if (map_->hasFloatLayer(layer)) raster_.push_back({&map_->floatLayer(layer), t->weight});
  }
  for (const CostTermInstance* t : model_->poseTerms())
    pose_terms_.push_back({t->term.get(), t->name, t->weight});
  lethal_ = map_->hasFloatLayer(kLethalLayer) ? &map_->floatLayer(kLethalLayer) : nullptr;
  occupancy_ = map_->hasFloatLayer(layers::kOccupancy) ? &map_->floatLayer(layers::kOccupancy)
                                                       : nullptr;
  auto it = changed.find(kLethalLayer);
  if (occupancy_ && it != changed.end()) body_.updateObstacles(*occupancy_, it->second);
}

double EdgeEvaluator::rasterIntegrand(CellIndex c) const {
  double v = 1.0;
  for (const RasterTerm& t : raster_) {
    const float x = (*t.layer)[c];
    v += t.weight * (std::isnan(x) ? unknown_cost_ : double(x));
  }
  return v;
}

double EdgeEvaluator::poseIntegrand(const Pose2& p, EdgeEvaluation& out, double s) const {
  double v = 0.0;
  for (const PoseTerm& t : pose_terms_) {
    const PoseTermResult r = t.term->evaluatePose(*map_, p);
    if (r.lethal && out.admissible) {
      out.admissible = false;
      out.check = t.name;
      out.reason = r.reason;
      out.at_s = s;
    }
    v += t.weight * r.cost;
  }
  return v;
}

bool EdgeEvaluator::footprintClear(const Pose2& p, EdgeEvaluation& out, double s) const {
  const GridGeometry& g = map_->geometry();
  const CellIndex centre = g.cellAtUnchecked(p.position());
  bool near_obstacle = false;
  auto reject = [&](const char* check, std::string why, CellIndex c) {
    out.admissible = false, out.check = check, out.reason = std::move(why), out.cell = c;
    out.at_s = s;
    return false;
  };
  for (const CellIndex& o : footprint_.at(p.yaw)) {
    const CellIndex c{centre.ix + o.ix, centre.iy + o.iy};
    if (!g.contains(c)) return reject("map", "the vehicle footprint leaves the map", c);
    if (!lethal_ || (*lethal_)[c] < 0.5f) continue;
    if (occupancy_ && (*occupancy_)[c] > 0.5f)
      near_obstacle = true;  // the conservative footprint touches it: ask FCL
    else
      return reject("lethal", "lethal terrain under the footprint", c);
  }
  if (near_obstacle && body_.collides(p))
    return reject("collision", "the body collides with an obstacle", centre);
  return true;
}

void EdgeEvaluator::checkSegment(const Pose2& start, const PrimitiveSegment& seg, double s0,
                                 EdgeEvaluation& out) const {
  const double len = std::abs(seg.length), sign = seg.length < 0 ? -1.0 : 1.0;
  const int steps = std::max(1, int(std::ceil(len / params_.sample_step)));
  CellIndex last{-1 << 30, 0};
  const std::vector<CellIndex>* last_bin = nullptr;
  for (int i = 0; i <= steps && out.admissible; ++i) {
    const double t = len * i / steps;
    const Pose2 p = advanceAlongArc(start, seg.curvature, sign * t);
    if (!map_->geometry().containsWorld(p.position())) {
      out.admissible = false, out.check = "map", out.reason = "the edge leaves the map";
      out.at_s = s0 + t;
      return;
    }
    // Consecutive samples in the same cell with the same heading bin see the same footprint.
    const CellIndex c = map_->geometry().cellAtUnchecked(p.position());
    const std::vector<CellIndex>* bin = &footprint_.at(p.yaw);
    if (c == last && bin == last_bin) continue;
    last = c, last_bin = bin;
    footprintClear(p, out, s0 + t);
  }
}

void EdgeEvaluator::integrateSegment(const Pose2& start, const PrimitiveSegment& seg, double s0,
                                     EdgeEvaluation& out) const {
  const double len = std::abs(seg.length), sign = seg.length < 0 ? -1.0 : 1.0;
  thread_local std::vector<double> cuts;
  cuts.clear();
  cuts.push_back(0.0);
  cuts.push_back(len);
  appendGridCrossings(start, seg.curvature, seg.length, map_->geometry(), cuts);
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1], h = b - a;
    if (h <= 1e-12) continue;
    const Pose2 mid = advanceAlongArc(start, seg.curvature, sign * 0.5 * (a + b));
    const CellIndex c = map_->geometry().cellAtUnchecked(mid.position());
    out.cost += h * rasterIntegrand(c);
    if (pose_terms_.empty()) continue;
    for (std::size_t k = 0; k < gl_nodes_.size(); ++k) {
      const double t = a + h * gl_nodes_[k];
      out.cost += h * gl_weights_[k] *
                  poseIntegrand(advanceAlongArc(start, seg.curvature, sign * t), out, s0 + t);
    }
  }
}

EdgeEvaluation EdgeEvaluator::evaluate(const Primitive& primitive) const {
  EdgeEvaluation out;
  Pose2 p = primitive.start;
  double s = 0.0;
  for (const auto& seg : primitive.segments) {
    checkSegment(p, seg, s, out);
    if (!out.admissible) break;
    integrateSegment(p, seg, s, out);
    if (!out.admissible) break;
    s += std::abs(seg.length);
    p = advanceAlongArc(p, seg.curvature, seg.length);
  }
  out.length = primitive.length();
  if (!out.admissible) out.cost = INFINITY;
  return out;
}

EdgeEvaluation EdgeEvaluator::checkPose(const Pose2& pose) const {
  EdgeEvaluation out;
  if (!map_->geometry().containsWorld(pose.position())) {
    out.admissible = false, out.check = "map", out.reason = "the pose is off the map";
    return out;
  }
  if (footprintClear(pose, out, 0.0)) poseIntegrand(pose, out, 0.0);
  if (!out.admissible) out.cost = INFINITY;
  return out;
}

}  // namespace tp
