#pragma once

#include "tp/plugins/cost_term.hpp"

namespace tp::plugins {

// Vehicle attitude at a pose (paper §III, SPEC §3): the four wheel contacts (+-L/2, +-T/2 in
// the body frame) are settled on the DEM (bilinear) and a plane is fitted through them; the
// body's z axis is the plane normal and its x axis the heading projected onto the plane, and
// alpha, beta are its ZYX pitch and roll. Penalty
//   C_att = max(0, (|alpha| - alpha_max)/alpha_max) + max(0, (|beta| - beta_max)/beta_max)
// with alpha_max/beta_max = penalty_start * the vehicle's pitch/roll limits. Lethal beyond the
// limits. Heading-dependent, so evaluated per pose, never as a raster.
class AttitudeCost final : public CostTerm {
 public:
  static ParamSchema schema();

  void configure(const PluginContext& context) override;
  CostTermLayers layers() const override;
  void update(TerrainMap&, const CellRegion&) override {}
  bool isPoseTerm() const override { return true; }
  void bindMap(const TerrainMap& map) override;
  PoseTermResult evaluatePose(const TerrainMap& map, const OrientedPose& pose) const override;

 private:
  double half_wheelbase_ = 0.0;
  double half_track_ = 0.0;
  double pitch_limit_ = 0.0, roll_limit_ = 0.0;
  double alpha_max_ = 0.0, beta_max_ = 0.0;
  double tan_alpha_max_ = 0.0, tan_beta_max_ = 0.0;
  const TerrainMap* bound_map_ = nullptr;
  const FloatLayer* elevation_ = nullptr;
  bool unknown_is_lethal_ = true;
};

}  // namespace tp::plugins
