#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "cell_hits.hpp"
#include "cell_set.hpp"
#include "elevation_mosaic.hpp"
#include "mapping_params.hpp"
#include "residual_grid.hpp"
#include "tp/map/layer.hpp"

namespace tp::perception {

// What the ground is under each cell, from the elevation mosaic, the per-cell hits and the
// prior: the height a cell's obstacle band starts from, and the elevation the belief should
// hold (SPEC §6).
//
// The mosaic keeps the lowest surface each cell returned. That is the ground only where the
// ground itself was seen: in a cell hit only on an obstacle's face (a post, a fence) it is the
// face's lowest return. Heights are compared as residuals r = mosaic - prior (the prior carries
// the hills, so the residual is nearly flat). A cell's mosaic is ground unless
//  - it is "lifted": its residual rises more than ground_step_m + ground_slope * distance above
//    that of an observed cell within ground_radius_m; or
//  - it "stands" (the cell returned points obstacle_min_height_m .. obstacle_max_height_m above
//    its mosaic: a face above its lowest return) without "support": no observed cell within the
//    radius that does not stand lies within that same tolerance of it. A post or a fence seen
//    before any ground around it is a cluster of standing cells;
//  - or no other cell within the radius was observed (a lone return cannot be checked).
//
// Where a cell's mosaic is ground, that is its ground. Elsewhere the observed cells around bound
// it: the ground cannot be higher than prior + min over them of (r + ground_slope * distance)
// (the mosaic never lies below the ground), nor than the cell's own mosaic, and the band starts
// from that bound, so that ground returns cannot fall into it. With no observed cell within the
// radius the ground is unknown and the cell is left out of the obstacle decision.
//
// The elevation written is the mosaic on ground cells, and everywhere else the prior plus the
// prior's error as the ground cells around measured it (ResidualGrid), so that neither an
// obstacle's face nor the prior's error between a ring of observed cells and the gaps next to it
// is a step for the slope term. Beyond one residual_spacing_m of any such cell the correction is
// 0 and the prior stays bit for bit. Where the prior is unknown (NaN) there is nothing to
// correct: ground cells get the mosaic, the others stay unknown (and the neighbourhood tests
// compare absolute heights there, so that ground_slope bounds the terrain's own slope).
//
// Everything a cell's answers depend on lies within the radius of it, so the answers are kept
// per cell and recomputed (classify()) for the cells within the radius of one whose mosaic moved
// (collectAffected()) or that started to stand (hitAdded()).
class GroundModel {
 public:
  // `prior` is the belief's elevation before any scan (NaN: unknown, taken as 0 for residuals).
  GroundModel(const ElevationMosaic& mosaic, const CellHits& hits, FloatLayer prior,
              const MappingParams& params);

  // As of the last classify() of the cell.
  bool isGround(CellIndex c) const { return ground_[index(c)] != 0; }
  bool stands(CellIndex c) const { return stands_[index(c)] != 0; }
  // The ground the obstacle band of `c` starts from; nullopt where unknown.
  std::optional<double> bandGround(CellIndex c) const {
    const float g = band_[c];
    return std::isnan(g) ? std::nullopt : std::optional<double>(g);
  }
  // What the belief's elevation layer should hold at `c`.
  float elevation(CellIndex c) const;
  // The ground at `c` as the ground cells around measure it (the prior plus its measured
  // error), whatever `c`'s own mosaic: what an obstacle's cell holds.
  float groundAround(CellIndex c) const;
  // Whether the surface observed at `c` is level with the terrain: within obstacle_min_height_m
  // of the prior as the ground around corrects it. Not so on a boulder's top or a pit's floor,
  // nor where `c` was never observed or the prior is unknown.
  bool level(CellIndex c) const;
  const FloatLayer& prior() const { return prior_; }
  int radiusCells() const { return radius_; }

  // Of the cells the mosaic fused returns into, those whose height moved by more than
  // `threshold` since they last counted (or were observed for the first time): every cell within
  // the radius of one of them is added to `affected`.
  void collectAffected(const CellSet& touched, double threshold, CellSet& affected);
  // After CellHits gained a voxel in `c`: if that changes whether `c` stands, the cells within
  // the radius are added to `affected`.
  void hitAdded(CellIndex c, CellSet& affected);
  // Classifies the affected cells anew and feeds the residual grid. Adds to `band_moved` the
  // cells whose band ground moved by more than `epsilon` (or became known), and to
  // `elevation_cells` the affected cells and every cell whose correction moved by more than
  // `epsilon`.
  void classify(const CellSet& affected, double epsilon, CellSet& band_moved,
                CellSet& elevation_cells);

 private:
  struct Offset {
    int dx, dy;
    std::ptrdiff_t linear;  // dy * nx + dx
    float allowance;        // ground_step_m + ground_slope * distance [m]
  };
  // Over the observed cells within the radius (c excluded): the bound on c's residual (without
  // the step), whether there is any, whether one that does not stand is level with c, and
  // whether one stands.
  struct Neighbourhood {
    float bound;
    bool any;
    bool support;
    bool standing;
  };
  template <bool kChecked>
  Neighbourhood neighbourhood(CellIndex c) const;
  bool computeStands(CellIndex c) const;
  void addWindow(CellIndex c, CellSet& affected) const;
  bool onMap(CellIndex c) const { return c.ix >= 0 && c.iy >= 0 && c.ix < nx_ && c.iy < ny_; }
  std::size_t index(CellIndex c) const { return std::size_t(c.iy) * std::size_t(nx_) + c.ix; }
  float priorOrZero(CellIndex c) const {
    const float p = prior_[c];
    return std::isnan(p) ? 0.0f : p;
  }

  const ElevationMosaic& mosaic_;
  const CellHits& hits_;
  FloatLayer prior_;
  FloatLayer residual_;  // mosaic - prior as each cell last counted (NaN: never observed)
  FloatLayer band_;      // bandGround (NaN: unknown)
  std::vector<std::uint8_t> stands_;
  std::vector<std::uint8_t> ground_;
  ResidualGrid grid_;
  float step_;
  float residual_max_;
  double band_low_, band_high_;  // obstacle_min_height_m, obstacle_max_height_m
  int radius_;
  int nx_, ny_;
  std::vector<Offset> offsets_;  // the window without its centre, nearest first
};

}  // namespace tp::perception
