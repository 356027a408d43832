#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tp/cost/edge_evaluator.hpp"
#include "tp/motion/state_lattice.hpp"

namespace tp {

// J(e) of lattice edges, equal to EdgeEvaluator::evaluate(lattice.motion(s, p)).cost, but
// priced from a per-primitive stencil instead of integrating the motion afresh.
//
// Why it is exact: when the lattice resolution is a whole multiple m of the map's cell size, a
// lattice state's position has the same phase inside its cell everywhere, so a primitive
// crosses the same relative cells, with the same sub-interval lengths and heading bins,
// wherever it starts. Its raster part of J is then a dot product over precomputed (cell offset,
// length) pairs in the evaluator's order, its conservative footprint a precomputed list of cell
// offsets, and its pose-term quadrature nodes fixed offsets from the start.
//
// What falls back to the evaluator (so every answer, cost and admissibility, stays its answer):
// lattice and map not commensurate; a primitive whose decomposition sits on a rounding edge (a
// piece's midpoint near the on-grid-line tolerance, a piece near kGrazeLength, a heading on a
// bin boundary, an arc whose apex inside the segment touches a grid line: see cellSpans, which
// makes paths along grid lines and tangent to them at their ends position-independent); an
// edge near the map's
// border; an edge whose body may touch an obstacle within 0.1 mm (the FCL narrow phase decides
// there); a pose term that says lethal. Near obstacles the evaluator asks FCL whether the body
// box at each sub-interval's midpoint pose overlaps an occupied cell; those poses are fixed
// relative to the start, so each (pose, cell) pair is classified once by a separating-axis test
// with a 0.1 mm margin (certainly overlapping, certainly apart, or too close to call). A
// footprint on lethal terrain that is no obstacle is +inf without the evaluator: it rejects any
// such edge.
class LatticeEdgeCosts {
 public:
  // Both must outlive this object. Reads the evaluator's cost model, footprint table, body box
  // and quadrature order.
  LatticeEdgeCosts(const StateLattice& lattice, const EdgeEvaluator& evaluator);

  // J(e), +inf when inadmissible.
  double cost(const LatticeState& from, const LatticePrimitive& primitive) const;
  // Re-reads which layers J reads (call after layers were added, as EdgeEvaluator::onMapChanged
  // does; the pointers stay valid until a layer is removed).
  void refreshLayers();

  bool commensurate() const { return m_ > 0; }
  // Primitives priced from their stencil (the rest always go to the evaluator).
  std::size_t stencilPrimitives() const;
  std::uint64_t fastEvaluations() const { return fast_; }
  std::uint64_t fallbackEvaluations() const { return fallback_; }

 private:
  struct Run {  // cells [offset, offset + length) of one map row
    std::ptrdiff_t offset;
    int length;
  };
  struct RasterStep {  // one sub-interval: the cell its midpoint lies in and its length
    std::ptrdiff_t offset;
    double length;
  };
  struct BodyCell {  // a cell the body box at one checked pose may overlap
    std::ptrdiff_t offset;
    bool sure;  // overlaps by more than the margin (else too close to call)
  };
  enum class Footprint { clear, lethal_terrain, near_obstacle };
  enum class Body { clear, collides, unsure };
  struct PoseNode {  // one Gauss-Legendre node: pose relative to its segment's start
    double dx, dy, yaw, cos_yaw, sin_yaw, weight;  // weight: GL weight * piece length
  };
  struct Segment {  // ranges into raster / nodes, in the evaluator's order of summation
    std::size_t raster_end = 0, nodes_end = 0;
    double end_dx = 0.0, end_dy = 0.0;  // the next segment's start, relative to this one's
  };
  struct Stencil {
    bool usable = false;
    int cx0 = 0, cy0 = 0, cx1 = 0, cy1 = 0;  // bounding box of the midpoint cells, relative
    std::vector<Run> footprint;
    std::vector<std::ptrdiff_t> centres;  // the cells of the checked poses, distinct
    std::vector<BodyCell> body;           // over all checked poses
    std::vector<RasterStep> raster;
    std::vector<PoseNode> nodes;
    std::vector<Segment> segments;
  };
  struct RasterLayer {
    const float* data;
    double weight;
  };

  Stencil build(const LatticePrimitive& p) const;
  bool touchesBoundary(const Pose2& start, const PrimitiveSegment& seg) const;
  bool fragilePieces(const Pose2& start, const PrimitiveSegment& seg,
                     const std::vector<double>& cuts) const;
  bool buildSegment(const Pose2& start, const PrimitiveSegment& seg, Stencil& st,
                    std::vector<CellIndex>& cells) const;
  void buildNodes(const Pose2& start, const PrimitiveSegment& seg, Stencil& st) const;
  double integrand(std::ptrdiff_t cell) const;
  bool insideMargin(const Stencil& st, int bx, int by) const;
  Footprint classify(const Stencil& st, std::ptrdiff_t base) const;
  Body bodyCheck(const Stencil& st, std::ptrdiff_t base) const;
  void addBodyCells(const Pose2& pose, CellIndex centre, int bin, Stencil& st) const;
  bool addPoseTerms(const Stencil& st, const Segment& seg, std::size_t node0, double x0, double y0,
                    double& cost) const;
  double stencilCost(const Stencil& st, std::ptrdiff_t base, const LatticeState& from) const;
  double fallback(const LatticeState& from, const LatticePrimitive& primitive) const;

  const StateLattice* lattice_;
  const EdgeEvaluator* evaluator_;
  double body_length_, body_width_;
  int m_ = 0;                    // lattice resolution / cell size; 0 when not a whole number
  int base_x_ = 0, base_y_ = 0;  // the cell of lattice position (0, 0)
  double unknown_cost_ = 0.0;
  std::vector<Stencil> stencils_;  // parallel to lattice.primitives()
  std::vector<RasterLayer> raster_;
  std::vector<const CostTerm*> pose_terms_;
  std::vector<double> pose_weights_;
  const float* lethal_ = nullptr;
  const float* occupied_ = nullptr;
  mutable std::uint64_t fast_ = 0, fallback_ = 0;
};

}  // namespace tp
