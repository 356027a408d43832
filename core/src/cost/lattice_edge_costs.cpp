#include "tp/cost/lattice_edge_costs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tp/cost/cell_spans.hpp"
#include "tp/cost/gauss_legendre.hpp"
#include "tp/geometry/arc_motion.hpp"

namespace tp {

namespace {

// How close (in cells, or bins) a value may come to the place where the evaluator's rounding
// decides between two cells before the stencil refuses the primitive. Absolute positions of up
// to 1e5 cells carry rounding of about 1e-11 cells, far below it.
constexpr double kFragile = 1e-7;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool nearInteger(double v) { return std::abs(v - std::round(v)) < kFragile; }

// Body-cell overlaps closer than this (m) to touching are left to FCL, whose tolerances are far
// smaller.
constexpr double kContactMargin = 1e-4;

}  // namespace

LatticeEdgeCosts::LatticeEdgeCosts(const StateLattice& lattice, const EdgeEvaluator& evaluator)
    : lattice_(&lattice),
      evaluator_(&evaluator),
      body_length_(evaluator.bodyLength()),
      body_width_(evaluator.bodyWidth()) {
  const double ratio = lattice.resolution() * evaluator.map().geometry().inverseResolution();
  if (std::round(ratio) >= 1.0 && std::abs(ratio - std::round(ratio)) < 1e-9)
    m_ = int(std::round(ratio));
  unknown_cost_ = evaluator.costModel().fusion().unknown_cost;
  refreshLayers();
  stencils_.reserve(lattice.primitives().size());
  for (const LatticePrimitive& p : lattice.primitives())
    stencils_.push_back(m_ > 0 ? build(p) : Stencil{});
}

void LatticeEdgeCosts::refreshLayers() {
  // The same lists EdgeEvaluator::onMapChanged makes.
  const TerrainMap& map = evaluator_->map();
  const CostModel& model = evaluator_->costModel();
  raster_.clear();
  for (const CostTermInstance* t : model.rasterTerms()) {
    const std::string& layer = t->term->layers().cost;
    if (map.hasFloatLayer(layer))
      raster_.push_back({map.floatLayer(layer).data().data(), t->weight});
  }
  pose_terms_.clear();
  pose_weights_.clear();
  for (const CostTermInstance* t : model.poseTerms()) {
    pose_terms_.push_back(t->term.get());
    pose_weights_.push_back(t->weight);
  }
  lethal_ = map.hasFloatLayer(kLethalLayer) ? map.floatLayer(kLethalLayer).data().data() : nullptr;
  occupied_ = map.hasFloatLayer(layers::kOccupancy)
                  ? map.floatLayer(layers::kOccupancy).data().data()
                  : nullptr;
}

std::size_t LatticeEdgeCosts::stencilPrimitives() const {
  return std::size_t(
      std::count_if(stencils_.begin(), stencils_.end(), [](const Stencil& s) { return s.usable; }));
}

LatticeEdgeCosts::Stencil LatticeEdgeCosts::build(const LatticePrimitive& p) const {
  // The evaluator's decomposition of the primitive driven from lattice position (0, 0); cells
  // are absolute cells of that motion, so lattice position (ix, iy) adds (m ix, m iy).
  Stencil st;
  st.cx0 = st.cy0 = 1 << 30, st.cx1 = st.cy1 = -(1 << 30);
  std::vector<CellIndex> cells;  // the conservative footprint, relative
  const Primitive motion = lattice_->motion({0, 0, p.start_heading}, p);
  Pose2 start = motion.start;
  for (const PrimitiveSegment& seg : motion.segments) {
    if (!buildSegment(start, seg, st, cells)) return Stencil{};
    // Pose-term nodes relative to their segment's start, so that adding the absolute start
    // rounds exactly as the evaluator's closed forms (start.x + f(yaw, kappa, u)) do: the poses
    // are bit for bit the evaluator's (a pose term may be an iterative fit, which would
    // magnify a rounding difference far beyond one ulp).
    const Pose2 local{0.0, 0.0, start.yaw};
    buildNodes(local, seg, st);
    const Pose2 end = advanceAlongArc(local, seg.curvature, seg.length);
    st.segments.push_back({st.raster.size(), st.nodes.size(), end.x, end.y});
    start = advanceAlongArc(start, seg.curvature, seg.length);
  }
  if (st.raster.empty()) return Stencil{};
  // Row runs of the footprint: contiguous loads the compiler can vectorise.
  const std::ptrdiff_t nx = evaluator_->map().geometry().nx();
  std::vector<std::ptrdiff_t> lin;
  for (const CellIndex& c : cells) lin.push_back(std::ptrdiff_t(c.iy) * nx + c.ix);
  std::sort(lin.begin(), lin.end());
  lin.erase(std::unique(lin.begin(), lin.end()), lin.end());
  for (std::ptrdiff_t i : lin)
    if (!st.footprint.empty() && st.footprint.back().offset + st.footprint.back().length == i)
      ++st.footprint.back().length;
    else
      st.footprint.push_back({i, 1});
  st.usable = true;
  return st;
}

bool LatticeEdgeCosts::touchesBoundary(const Pose2& start, const PrimitiveSegment& seg) const {
  // Where an arc's heading is parallel to an axis inside the segment, the arc may touch a grid
  // line or dip across it by less than the rounding of its absolute position: the crossings
  // there are ill-conditioned (cellSpans merges a touch within rounding, but not a dip of
  // 1e-11 cells, whose piece is ~1e-5 m long). Straight segments and tangents at the ends are
  // cellSpans' business (their pieces lie on the line or are shorter than kGrazeLength).
  const GridGeometry& g = evaluator_->map().geometry();
  const double len = std::abs(seg.length), sign = seg.length < 0 ? -1.0 : 1.0;
  const double turn = seg.curvature * sign * len;
  if (turn == 0.0) return false;
  const double y0 = std::min(start.yaw, start.yaw + turn),
               y1 = std::max(start.yaw, start.yaw + turn);
  const ArcMotion arc(start, seg.curvature);
  for (long k = long(std::floor(y0 / M_PI_2 - 1e-6)); k <= long(std::ceil(y1 / M_PI_2 + 1e-6));
       ++k) {
    const double s = (double(k) * M_PI_2 - start.yaw) / (seg.curvature * sign);
    if (!(s > 1e-9 && s < len - 1e-9)) continue;
    const Eigen::Vector2d d = (arc.at(sign * s).position() - g.origin()) * g.inverseResolution();
    if (nearInteger((k % 2 == 0) ? d.y() : d.x())) return true;
  }
  return false;
}

bool LatticeEdgeCosts::fragilePieces(const Pose2& start, const PrimitiveSegment& seg,
                                     const std::vector<double>& cuts) const {
  // cellSpans' decisions that rounding could flip elsewhere on the lattice: a piece within a
  // factor of 4 of kGrazeLength (merged or not), a piece's midpoint near kOnGridLine of a line
  // (put on it or not).
  const GridGeometry& g = evaluator_->map().geometry();
  const double sign = seg.length < 0 ? -1.0 : 1.0;
  const ArcMotion arc(start, seg.curvature);
  auto fragile = [](double v) {
    const double f = std::abs(v - std::round(v));
    return f >= 1e-2 * kOnGridLine && f < kFragile;
  };
  auto fragileAt = [&](double a, double b) {
    const Eigen::Vector2d d =
        (arc.at(sign * 0.5 * (a + b)).position() - g.origin()) * g.inverseResolution();
    return fragile(d.x()) || fragile(d.y());
  };
  bool any_long = false;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double h = cuts[i + 1] - cuts[i];
    if (h > 0.25 * kGrazeLength && h < 4.0 * kGrazeLength) return true;
    if (h < kGrazeLength) continue;
    any_long = true;
    if (fragileAt(cuts[i], cuts[i + 1])) return true;
  }
  // Only short pieces (a segment of a few um): one span, the cell of the segment's midpoint.
  return !any_long && cuts.back() > 1e-12 && fragileAt(0.0, cuts.back());
}

bool LatticeEdgeCosts::buildSegment(const Pose2& start, const PrimitiveSegment& seg, Stencil& st,
                                    std::vector<CellIndex>& cells) const {
  // Mirrors EdgeEvaluator::integrateSegment; false where its rounding could go either way.
  if (touchesBoundary(start, seg)) return false;
  const GridGeometry& g = evaluator_->map().geometry();
  const FootprintTable& fp = evaluator_->footprint();
  const double sign = seg.length < 0 ? -1.0 : 1.0;
  std::vector<double> cuts;
  std::vector<CellSpan> spans;
  cellSpans(start, seg, g, cuts, spans);
  if (fragilePieces(start, seg, cuts)) return false;
  const double bin = fp.binWidth();
  const ArcMotion arc(start, seg.curvature);
  CellIndex last_cell{-1 << 30, 0};
  long last_bin = -1L << 40;
  for (const CellSpan& span : spans) {
    const Pose2 mid = arc.at(sign * 0.5 * (span.a + span.b));
    const CellIndex c = span.cell;
    const double ya = start.yaw + seg.curvature * sign * span.a,
                 yb = start.yaw + seg.curvature * sign * span.b;
    if (nearInteger(ya / bin + 0.5) || nearInteger(yb / bin + 0.5)) return false;
    const long b0 = std::lround(std::min(ya, yb) / bin), b1 = std::lround(std::max(ya, yb) / bin);
    for (long k = b0; k <= b1; ++k) {
      if (c == last_cell && k == last_bin) continue;  // the evaluator checks this pose only once
      last_cell = c, last_bin = k;
      const int b = fp.binOf(double(k) * bin);
      for (const CellIndex& o : fp.bin(b)) cells.push_back({c.ix + o.ix, c.iy + o.iy});
      addBodyCells({mid.x, mid.y, double(k) * bin}, c, b, st);
      const std::ptrdiff_t centre = std::ptrdiff_t(c.iy) * g.nx() + c.ix;
      if (std::find(st.centres.begin(), st.centres.end(), centre) == st.centres.end())
        st.centres.push_back(centre);
    }
    st.cx0 = std::min(st.cx0, c.ix), st.cx1 = std::max(st.cx1, c.ix);
    st.cy0 = std::min(st.cy0, c.iy), st.cy1 = std::max(st.cy1, c.iy);
    st.raster.push_back({std::ptrdiff_t(c.iy) * g.nx() + c.ix, span.b - span.a});
  }
  return true;
}

void LatticeEdgeCosts::buildNodes(const Pose2& start, const PrimitiveSegment& seg,
                                  Stencil& st) const {
  // Mirrors EdgeEvaluator::integratePoseTerms: pieces of at most one cell, Gauss-Legendre nodes
  // on each, in the same order; poses relative to lattice position (0, 0).
  const double len = std::abs(seg.length), sign = seg.length < 0 ? -1.0 : 1.0;
  const int pieces =
      std::max(1, int(std::ceil(len * evaluator_->map().geometry().inverseResolution())));
  const double h = len / pieces;
  auto [x, w] = gaussLegendre(evaluator_->params().quadrature_order);
  std::vector<ArcStepper> steps;
  for (double xi : x) {
    const double node = 0.5 * (xi + 1.0);  // on [0, 1], rounded as the evaluator rounds it
    steps.emplace_back(start, seg.curvature, sign * h * node, sign * h);
  }
  for (int i = 0; i < pieces; ++i)
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const OrientedPose q = steps[k].pose();
      st.nodes.push_back({q.pose.x, q.pose.y, q.pose.yaw, q.cos_yaw, q.sin_yaw, h * (0.5 * w[k])});
      steps[k].next();
    }
}

void LatticeEdgeCosts::addBodyCells(const Pose2& pose, CellIndex centre, int bin,
                                    Stencil& st) const {
  // The cells FCL may find the body box (at this pose) overlapping: those of the conservative
  // footprint that a separating-axis test with the margin does not rule out.
  const GridGeometry& g = evaluator_->map().geometry();
  const double m = kContactMargin, half = 0.5 * g.resolution();
  for (const CellIndex& o : evaluator_->footprint().bin(bin)) {
    const CellIndex c{centre.ix + o.ix, centre.iy + o.iy};
    const Eigen::Vector2d sq = g.cellCenter(c);
    auto overlaps = [&](double grow) {
      return rectangleOverlapsSquare(pose.x, pose.y, pose.yaw, body_length_ + 2 * grow,
                                     body_width_ + 2 * grow, sq.x(), sq.y(), half + grow);
    };
    if (!overlaps(m)) continue;
    st.body.push_back({std::ptrdiff_t(c.iy) * g.nx() + c.ix, overlaps(-m)});
  }
}

double LatticeEdgeCosts::integrand(std::ptrdiff_t cell) const {
  // EdgeEvaluator::rasterIntegrand, term for term.
  double v = 1.0;
  for (const RasterLayer& t : raster_) {
    const float x = t.data[cell];
    v += t.weight * (std::isnan(x) ? unknown_cost_ : double(x));
  }
  return v;
}

bool LatticeEdgeCosts::insideMargin(const Stencil& st, int bx, int by) const {
  // Every midpoint cell at least the footprint's reach inside the map: the evaluator's "map"
  // rejections cannot happen and every footprint cell is on the map.
  const GridGeometry& g = evaluator_->map().geometry();
  const int r = evaluator_->footprint().reach();
  return bx + st.cx0 >= r && by + st.cy0 >= r && bx + st.cx1 < g.nx() - r &&
         by + st.cy1 < g.ny() - r;
}

LatticeEdgeCosts::Footprint LatticeEdgeCosts::classify(const Stencil& st,
                                                       std::ptrdiff_t base) const {
  if (!lethal_) return Footprint::clear;
  // The evaluator's fast path, pose by pose: no lethal cell within the footprint's reach of any
  // checked pose's cell clears every footprint.
  const LethalNeighbourhood& near = evaluator_->lethalNeighbourhood();
  if (std::all_of(st.centres.begin(), st.centres.end(),
                  [&](std::ptrdiff_t c) { return near.noneNear(std::size_t(base + c)); }))
    return Footprint::clear;
  bool any = false;  // the common case: one branch-free, vectorisable pass over the runs
  for (const Run& run : st.footprint) {
    const float* row = lethal_ + base + run.offset;
    for (int i = 0; i < run.length; ++i) any |= !(row[i] < 0.5f);  // NaN counts as lethal
  }
  if (!any) return Footprint::clear;
  // The evaluator's footprint loop: a lethal cell that is no obstacle rejects the edge outright;
  // lethal obstacle cells go to the narrow phase.
  for (const Run& run : st.footprint)
    for (int i = 0; i < run.length; ++i) {
      const std::ptrdiff_t j = base + run.offset + i;
      if (!(lethal_[j] < 0.5f) && !(occupied_ && occupied_[j] > 0.5f))
        return Footprint::lethal_terrain;
    }
  return Footprint::near_obstacle;
}

LatticeEdgeCosts::Body LatticeEdgeCosts::bodyCheck(const Stencil& st, std::ptrdiff_t base) const {
  // The footprint touches obstacles (all of its lethal cells are occupied), so the evaluator
  // asks FCL at some of the checked poses, and FCL collides exactly when the box overlaps an
  // occupied cell. A sure overlap with a lethal obstacle cell is a collision FCL is asked about
  // (that cell is in the pose's footprint); anything closer to call goes to the evaluator.
  for (const BodyCell& c : st.body) {
    const std::ptrdiff_t j = base + c.offset;
    if (!(occupied_[j] > 0.5f)) continue;
    if (!c.sure || lethal_[j] < 0.5f) return Body::unsure;
    return Body::collides;
  }
  return Body::clear;
}

bool LatticeEdgeCosts::addPoseTerms(const Stencil& st, const Segment& seg, std::size_t node0,
                                    double x0, double y0, double& cost) const {
  const TerrainMap& map = evaluator_->map();
  for (std::size_t n = node0; n < seg.nodes_end; ++n) {
    const PoseNode& q = st.nodes[n];
    const OrientedPose pose({x0 + q.dx, y0 + q.dy, q.yaw}, q.cos_yaw, q.sin_yaw);
    double v = 0.0;
    for (std::size_t t = 0; t < pose_terms_.size(); ++t) {
      const PoseTermResult r = pose_terms_[t]->evaluatePose(map, pose);
      if (r.lethal) return false;
      v += pose_weights_[t] * r.cost;
    }
    cost += q.weight * v;
  }
  return true;
}

double LatticeEdgeCosts::fallback(const LatticeState& from, const LatticePrimitive& p) const {
  ++fallback_;
  return evaluator_->evaluate(lattice_->motion(from, p)).cost;
}

double LatticeEdgeCosts::cost(const LatticeState& from, const LatticePrimitive& p) const {
  const Stencil& st = stencils_[std::size_t(&p - lattice_->primitives().data())];
  if (!st.usable) return fallback(from, p);
  const int bx = from.ix * m_, by = from.iy * m_;
  if (!insideMargin(st, bx, by)) return fallback(from, p);
  const std::ptrdiff_t base = std::ptrdiff_t(by) * evaluator_->map().geometry().nx() + bx;
  switch (classify(st, base)) {
    case Footprint::clear:
      break;
    case Footprint::lethal_terrain:
      ++fast_;
      return kInfinity;
    case Footprint::near_obstacle:
      switch (bodyCheck(st, base)) {
        case Body::clear:
          break;
        case Body::collides:
          ++fast_;
          return kInfinity;
        case Body::unsure:
          return fallback(from, p);
      }
  }
  return stencilCost(st, base, from);
}

double LatticeEdgeCosts::stencilCost(const Stencil& st, std::ptrdiff_t base,
                                     const LatticeState& from) const {
  // The lattice's motion() starts at (ix r, iy r): the same doubles the evaluator starts from.
  double x = from.ix * lattice_->resolution(), y = from.iy * lattice_->resolution();
  double cost = 0.0;
  std::size_t r = 0, node = 0;
  for (const Segment& seg : st.segments) {
    for (; r < seg.raster_end; ++r)
      cost += st.raster[r].length * integrand(base + st.raster[r].offset);
    if (!pose_terms_.empty() && !addPoseTerms(st, seg, node, x, y, cost))
      return fallback(from, lattice_->primitives()[std::size_t(&st - stencils_.data())]);
    node = seg.nodes_end;
    x = x + seg.end_dx, y = y + seg.end_dy;
  }
  ++fast_;
  return cost;
}

}  // namespace tp
