#pragma once

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tp/cost/body_collision.hpp"
#include "tp/cost/cost_model.hpp"
#include "tp/cost/lethal_neighbourhood.hpp"
#include "tp/cost/vehicle_footprint.hpp"
#include "tp/geometry/arc_motion.hpp"
#include "tp/plugins/primitive_set.hpp"
#include "tp/vehicle.hpp"

namespace tp {

// The cost of one edge, or the first reason it may not be driven.
struct EdgeEvaluation {
  bool admissible = true;
  double cost = 0.0;    // J(e); +inf when inadmissible
  double length = 0.0;  // |arc length|
  std::string check;    // what rejected it: "map", "lethal", "collision" or a pose term's name
  std::string reason;
  std::optional<CellIndex> cell;  // the cell at fault, where there is one
  double at_s = 0.0;              // arc length at which it was rejected
  bool over_limit = false;        // evaluate(p, limit) stopped: J would exceed the limit
};

struct EdgeEvaluatorParams {
  int quadrature_order = 2;  // Gauss-Legendre points per sub-interval (exact to cubics)
  double clearance_m = 0.0;  // the checked body is the footprint grown by this on every side
};

// The one interface through which every planner prices and checks motion (SPEC §3):
//   J(e) = integral over e of [1 + sum_t lambda_t c_t + sum_p lambda_p C_p(pose)] ds
// with raster terms c_t constant per cell, integrated exactly on sub-intervals split where the
// path crosses a cell boundary, and pose terms C_p (attitude) by m-point Gauss-Legendre on
// pieces of at most one cell; J >= length always, which keeps the Euclidean heuristic
// admissible.
// Admissible when every pose stays on the map, no cell of the conservative footprint is lethal
// (terrain), the body box does not collide with an obstacle (FCL narrow phase, only when the
// footprint touches an occupied cell), and no pose term says lethal at a quadrature node. The
// footprint is checked once per cell the path crosses and heading bin it sweeps, so no pose of
// the edge escapes the grid check.
class EdgeEvaluator {
 public:
  EdgeEvaluator(const TerrainMap& map, const CostModel& model, const Vehicle& vehicle,
                EdgeEvaluatorParams params = {});

  EdgeEvaluation evaluate(const Primitive& primitive) const;
  // The same, but a search that only wants edges cheaper than `cost_limit` (an RRT* parent or
  // rewiring test) is answered as soon as J must exceed it: the integral so far plus the
  // length still to go (J >= length) beyond the limit. Such an edge comes back inadmissible
  // with `over_limit` (check "cost_limit"); every edge with J < cost_limit is priced exactly as
  // by evaluate(p), so the search takes the same decisions, only sooner.
  EdgeEvaluation evaluate(const Primitive& primitive, double cost_limit) const;
  // Admissibility for ground the vehicle has just driven (its trail, retraced in reverse): on
  // the map and clear of obstacles (the body, with the clearance) only. The terrain there was
  // drivable a moment ago, whatever the belief now says of it (a soil label, a noisy slope);
  // J is the length.
  EdgeEvaluation evaluateObstaclesOnly(const Primitive& primitive) const;
  // Admissibility of one pose (reason filled when it is not).
  EdgeEvaluation checkPose(const Pose2& pose) const;
  // Call after CostModel::update with what it returned (obstacles feed the FCL octree).
  void onMapChanged(const RegionChanges& changed);

  const TerrainMap& map() const { return *map_; }
  // What J(e) is made of, for precomputed forms of it (LatticeEdgeCosts).
  const CostModel& costModel() const { return *model_; }
  const EdgeEvaluatorParams& params() const { return params_; }
  const FootprintTable& footprint() const { return footprint_; }
  // Lethal cells within the footprint's reach of each cell, current with the last onMapChanged.
  const LethalNeighbourhood& lethalNeighbourhood() const { return near_lethal_; }
  // The body the planner keeps clear of obstacles: the vehicle's footprint plus the clearance.
  double bodyLength() const { return body_length_; }
  double bodyWidth() const { return body_width_; }

 private:
  struct RasterTerm {
    const FloatLayer* layer;
    double weight;
  };
  struct PoseTerm {
    const CostTerm* term;
    std::string name;
    double weight;
  };
  double rasterIntegrand(CellIndex c) const;
  double poseIntegrand(const OrientedPose& p, EdgeEvaluation& out, double s) const;
  // What evaluate(p, limit) stops at: J so far plus the length after `s` beyond `limit`.
  struct CostLimit {
    double limit = INFINITY;
    double length = 0.0;  // the whole primitive's
    bool terrain = true;  // false: evaluateObstaclesOnly()
    bool exceeded(double cost_so_far, double s) const;
  };
  EdgeEvaluation evaluate(const Primitive& primitive, const CostLimit& limit) const;
  void integrateSegment(const Pose2& start, const PrimitiveSegment& seg, double s0,
                        const CostLimit& limit, EdgeEvaluation& out) const;
  void integratePoseTerms(const ArcMotion& arc, double len, double sign, double s0,
                          const CostLimit& limit, EdgeEvaluation& out) const;
  bool footprintClear(const Pose2& p, CellIndex centre, EdgeEvaluation& out, double s,
                      bool terrain = true) const;
  bool bodyTouches(const Pose2& p, CellIndex cell) const;

  const TerrainMap* map_;
  const CostModel* model_;
  EdgeEvaluatorParams params_;
  double unknown_cost_ = 0.0;
  std::vector<RasterTerm> raster_;
  std::vector<PoseTerm> pose_terms_;
  const FloatLayer* lethal_ = nullptr;
  const FloatLayer* occupancy_ = nullptr;
  FootprintTable footprint_;
  LethalNeighbourhood near_lethal_;                            // the footprint check's fast path
  std::vector<std::vector<std::ptrdiff_t>> footprint_deltas_;  // per bin: dy * nx + dx
  BodyCollisionChecker body_;
  double body_length_ = 0.0, body_width_ = 0.0;
  std::vector<double> gl_nodes_, gl_weights_;  // on [0, 1]
};

}  // namespace tp
