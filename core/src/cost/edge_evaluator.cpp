#include "tp/cost/edge_evaluator.hpp"

#include <algorithm>
#include <cmath>

#include "tp/cost/cell_spans.hpp"
#include "tp/cost/gauss_legendre.hpp"
#include "tp/geometry/arc_motion.hpp"

namespace tp {

namespace {

void overLimit(EdgeEvaluation& out, double s) {
  out.admissible = false, out.over_limit = true, out.check = "cost_limit";
  out.reason = "J exceeds the cost limit", out.at_s = s;
}

}  // namespace

EdgeEvaluator::EdgeEvaluator(const TerrainMap& map, const CostModel& model, const Vehicle& v,
                             EdgeEvaluatorParams params)
    : map_(&map), model_(&model), params_(params), unknown_cost_(model.fusion().unknown_cost) {
  const double res = map.geometry().resolution();
  body_length_ = v.footprint_length_m + 2.0 * params_.clearance_m;
  body_width_ = v.footprint_width_m + 2.0 * params_.clearance_m;
  footprint_ = FootprintTable(body_length_, body_width_, res);
  for (int b = 0; b < footprint_.headingBins(); ++b) {
    footprint_deltas_.emplace_back();
    for (const CellIndex& o : footprint_.bin(b))
      footprint_deltas_.back().push_back(std::ptrdiff_t(o.iy) * map.geometry().nx() + o.ix);
  }
  near_lethal_ = LethalNeighbourhood(map.geometry().nx(), map.geometry().ny(), footprint_.reach());
  body_ = BodyCollisionChecker(body_length_, body_width_, map.geometry());
  auto [x, w] = gaussLegendre(params_.quadrature_order);
  for (std::size_t i = 0; i < x.size(); ++i) {
    gl_nodes_.push_back(0.5 * (x[i] + 1.0));
    gl_weights_.push_back(0.5 * w[i]);
  }
  onMapChanged({{kLethalLayer, map.geometry().full()}});
}

void EdgeEvaluator::onMapChanged(const RegionChanges& changed) {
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
  occupancy_ =
      map_->hasFloatLayer(layers::kOccupancy) ? &map_->floatLayer(layers::kOccupancy) : nullptr;
  auto it = changed.find(kLethalLayer);
  if (it == changed.end()) return;
  for (const CellRegion& r : it->second.regions()) {
    if (lethal_) near_lethal_.update(*lethal_, r);
    if (occupancy_) body_.updateObstacles(*occupancy_, r);
  }
}

double EdgeEvaluator::rasterIntegrand(CellIndex c) const {
  double v = 1.0;
  for (const RasterTerm& t : raster_) {
    const float x = (*t.layer)[c];
    v += t.weight * (std::isnan(x) ? unknown_cost_ : double(x));
  }
  return v;
}

double EdgeEvaluator::poseIntegrand(const OrientedPose& p, EdgeEvaluation& out, double s) const {
  double v = 0.0;
  for (const PoseTerm& t : pose_terms_) {
    const PoseTermResult r = t.term->evaluatePose(*map_, p);
    if (r.lethal && out.admissible) {
      out.admissible = false;
      out.check = t.name;
      out.reason = r.reason;
      out.at_s = s;
    }
    // NaN is what a term says where it cannot tell (as a raster term's NaN cell): unknown, not
    // free, and never a NaN in J that no comparison would catch.
    v += t.weight * (std::isnan(r.cost) ? unknown_cost_ : r.cost);
  }
  return v;
}

bool EdgeEvaluator::footprintClear(const Pose2& p, CellIndex centre, EdgeEvaluation& out, double s,
                                   bool terrain) const {
  const GridGeometry& g = map_->geometry();
  auto reject = [&](const char* check, std::string why, CellIndex c) {
    out.admissible = false, out.check = check, out.reason = std::move(why), out.cell = c;
    out.at_s = s;
    return false;
  };
  const int r = footprint_.reach();
  if (centre.ix < r || centre.iy < r || centre.ix >= g.nx() - r || centre.iy >= g.ny() - r)
    return reject("map", "the vehicle footprint leaves the map", centre);
  if (!lethal_) return true;
  const std::ptrdiff_t base = std::ptrdiff_t(g.linearIndex(centre));
  if (near_lethal_.noneNear(std::size_t(base))) return true;
  // Hot loop: one load per footprint cell through precomputed linear offsets.
  const int b = footprint_.binOf(p.yaw);
  const float* lethal = lethal_->data().data();
  const float* occupied = occupancy_ ? occupancy_->data().data() : nullptr;
  bool touches_obstacle = false;
  const auto& deltas = footprint_deltas_[b];
  for (std::size_t k = 0; k < deltas.size(); ++k) {
    const std::ptrdiff_t i = base + deltas[k];
    if (lethal[i] < 0.5f) continue;
    if (occupied && occupied[i] > 0.5f) {
      // The conservative footprint touches an obstacle cell: does the body at p? Most such
      // cells are outside the body, and a rectangle-square test says so in a few ns where an
      // FCL octree query costs microseconds; FCL decides the cases the test finds touching.
      if (!touches_obstacle) {
        const CellIndex o = footprint_.bin(b)[k];
        touches_obstacle = bodyTouches(p, {centre.ix + o.ix, centre.iy + o.iy});
      }
      continue;
    }
    if (!terrain) continue;
    const CellIndex o = footprint_.bin(b)[k];
    return reject("lethal", "lethal terrain under the footprint",
                  {centre.ix + o.ix, centre.iy + o.iy});
  }
  if (touches_obstacle && body_.collides(p))
    return reject("collision", "the body collides with an obstacle", centre);
  return true;
}

bool EdgeEvaluator::bodyTouches(const Pose2& p, CellIndex cell) const {
  const GridGeometry& g = map_->geometry();
  const Eigen::Vector2d c = g.cellCenter(cell);
  return rectangleOverlapsSquare(p.x, p.y, p.yaw, body_length_, body_width_, c.x(), c.y(),
                                 0.5 * g.resolution());
}

bool EdgeEvaluator::CostLimit::exceeded(double cost_so_far, double s) const {
  // The sum so far and the length to go are formed in another order than J's own sum: the
  // margin keeps an edge whose J lands within rounding of the limit on the exact path.
  return cost_so_far + (length - s) > limit * (1.0 + 1e-12) + 1e-12;
}

void EdgeEvaluator::integrateSegment(const Pose2& start, const PrimitiveSegment& seg, double s0,
                                     const CostLimit& limit, EdgeEvaluation& out) const {
  const double len = std::abs(seg.length), sign = seg.length < 0 ? -1.0 : 1.0;
  thread_local std::vector<double> cuts;
  thread_local std::vector<CellSpan> spans;
  const GridGeometry& g = map_->geometry();
  cellSpans(start, seg, g, cuts, spans);
  const double bin = footprint_.binWidth();
  const ArcMotion arc(start, seg.curvature);
  // Each span lies in one cell (up to pieces shorter than kGrazeLength): checking the footprint
  // of that cell for every heading bin the span sweeps covers every pose of it (the table is
  // conservative per cell and per bin), so admissibility is exact on the grid, not sampled.
  CellIndex last_cell{-1 << 30, 0};
  long last_bin = -1L << 40;
  for (const CellSpan& span : spans) {
    const Pose2 mid = arc.at(sign * 0.5 * (span.a + span.b));
    if (!g.containsWorld(mid.position())) {
      out.admissible = false, out.check = "map", out.reason = "the edge leaves the map";
      out.at_s = s0 + span.a;
      return;
    }
    const CellIndex c = span.cell;
    const double ya = start.yaw + seg.curvature * sign * span.a,
                 yb = start.yaw + seg.curvature * sign * span.b;
    const long b0 = std::lround(std::min(ya, yb) / bin), b1 = std::lround(std::max(ya, yb) / bin);
    for (long k = b0; k <= b1 && out.admissible; ++k) {
      if (c == last_cell && k == last_bin) continue;
      last_cell = c, last_bin = k;
      footprintClear({mid.x, mid.y, k * bin}, c, out, s0 + span.a, limit.terrain);
    }
    if (!out.admissible) return;
    out.cost += (span.b - span.a) * (limit.terrain ? rasterIntegrand(c) : 1.0);
    if (limit.exceeded(out.cost, s0 + span.b)) return overLimit(out, s0 + span.b);
  }
  if (out.admissible && limit.terrain && !pose_terms_.empty())
    integratePoseTerms(arc, len, sign, s0, limit, out);
}

void EdgeEvaluator::integratePoseTerms(const ArcMotion& arc, double len, double sign, double s0,
                                       const CostLimit& limit, EdgeEvaluation& out) const {
  // Pose terms kink where a wheel contact crosses a cell, not where the centre does, so they get
  // their own partition: pieces of at most one cell, m-point Gauss-Legendre on each. Node k of
  // every piece lies on an evenly spaced sequence, so each sequence is stepped by rotation; the
  // nodes are still visited in order of s, so a rejection names the first lethal pose.
  const int pieces = std::max(1, int(std::ceil(len * map_->geometry().inverseResolution())));
  const double h = len / pieces;
  thread_local std::vector<ArcStepper> steps;
  steps.clear();
  for (double node : gl_nodes_)
    steps.emplace_back(arc.start(), arc.curvature(), sign * h * node, sign * h);
  for (int i = 0; i < pieces && out.admissible; ++i) {
    for (std::size_t k = 0; k < steps.size(); ++k, steps[k - 1].next()) {
      const double t = h * (i + gl_nodes_[k]);
      out.cost += h * gl_weights_[k] * poseIntegrand(steps[k].pose(), out, s0 + t);
    }
    // The raster part of this segment is in already: what is left is the later segments'.
    if (out.admissible && limit.exceeded(out.cost, s0 + len))
      return overLimit(out, s0 + h * (i + 1));
  }
}

EdgeEvaluation EdgeEvaluator::evaluate(const Primitive& primitive) const {
  return evaluate(primitive, INFINITY);
}

EdgeEvaluation EdgeEvaluator::evaluate(const Primitive& primitive, double cost_limit) const {
  return evaluate(primitive, CostLimit{cost_limit, primitive.length()});
}

EdgeEvaluation EdgeEvaluator::evaluateObstaclesOnly(const Primitive& primitive) const {
  return evaluate(primitive, CostLimit{INFINITY, primitive.length(), false});
}

EdgeEvaluation EdgeEvaluator::evaluate(const Primitive& primitive, const CostLimit& limit) const {
  EdgeEvaluation out;
  if (limit.exceeded(0.0, 0.0)) {
    overLimit(out, 0.0);
    out.length = limit.length, out.cost = INFINITY;
    return out;
  }
  Pose2 p = primitive.start;
  double s = 0.0;
  for (const auto& seg : primitive.segments) {
    integrateSegment(p, seg, s, limit, out);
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
  const CellIndex c = cellOnGrid(map_->geometry(), pose.position());
  if (footprintClear(pose, c, out, 0.0)) poseIntegrand(pose, out, 0.0);
  if (!out.admissible) out.cost = INFINITY;
  return out;
}

}  // namespace tp
