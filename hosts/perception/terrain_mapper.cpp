#include "terrain_mapper.hpp"

#include <pcl/filters/voxel_grid.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "tp/diagnostics.hpp"
#include "tp/plan/stopwatch.hpp"

namespace tp::perception {

namespace {

MappingParams validated(MappingParams p) {
  p.validate();
  return p;
}

// The belief's grid moved to the origin: the frame the clouds and the octree live in.
GridGeometry localGrid(const GridGeometry& g) {
  return GridGeometry({0.0, 0.0}, g.resolution(), g.nx(), g.ny());
}

// Voxel columns must cover whole cells, or one voxel would answer for parts of two cells.
int cellsPerVoxel(const MappingParams& p, const GridGeometry& g) {
  const double ratio = p.octree_resolution_m / g.resolution();
  const int k = int(std::lround(ratio));
  if (k < 1 || std::abs(ratio - k) > 1e-6 * ratio)
    throw InputError("mapping.octree_resolution_m = " + messageNumber(p.octree_resolution_m) +
                     " m: must be a whole multiple of the belief map's cell size (" +
                     messageNumber(g.resolution()) + " m)");
  return k;
}

int ceilDiv(int a, int b) { return (a + b - 1) / b; }

bool isOccupied(float v) { return v > 0.5f; }  // as the cost model reads the layer

// The belief's elevation before any scan: the prior the ground model measures residuals from.
FloatLayer priorOf(const TerrainMap& belief) {
  if (belief.hasFloatLayer(layers::kElevation)) return belief.floatLayer(layers::kElevation);
  return FloatLayer(belief.geometry().nx(), belief.geometry().ny(), kUnknown);
}

}  // namespace

TerrainMapper::TerrainMapper(TerrainMap& belief, MappingParams params)
    : belief_(belief),
      params_(validated(params)),
      local_(localGrid(belief.geometry())),
      cells_per_voxel_(cellsPerVoxel(params_, belief.geometry())),
      columns_nx_(ceilDiv(local_.nx(), cells_per_voxel_)),
      columns_ny_(ceilDiv(local_.ny(), cells_per_voxel_)),
      columns_(std::size_t(columns_nx_) * columns_ny_,
               Column{0, 0, std::numeric_limits<std::int32_t>::min()}),
      mosaic_(belief.geometry(), params_.mahalanobis_gate),
      hits_(belief.geometry().resolution(), belief.geometry().nx(), belief.geometry().ny()),
      ground_(mosaic_, hits_, priorOf(belief), params_),
      octree_(params_),
      local_cloud_(new pcl::PointCloud<pcl::PointXYZ>),
      touched_(local_.nx(), local_.ny()),
      elevation_changed_(local_.nx(), local_.ny()),
      occupancy_changed_(local_.nx(), local_.ny()),
      soil_changed_(local_.nx(), local_.ny()),
      ground_moved_(local_.nx(), local_.ny()),
      elevation_cells_(local_.nx(), local_.ny()),
      band_moved_(local_.nx(), local_.ny()),
      recheck_(columns_nx_, columns_ny_),
      considered_(columns_nx_, columns_ny_) {
  if (ground_.radiusCells() < 1)
    throw InputError("mapping.ground_radius_m = " + messageNumber(params_.ground_radius_m) +
                     " m: must be at least the belief map's cell size (" +
                     messageNumber(local_.resolution()) + " m), or no neighbour is ever in reach");
  const double spacing = params_.residual_spacing_m / local_.resolution();
  if (spacing < 1.0 - 1e-9 || std::abs(spacing - std::round(spacing)) > 1e-6 * spacing)
    throw InputError("mapping.residual_spacing_m = " + messageNumber(params_.residual_spacing_m) +
                     " m: must be a whole multiple of the belief map's cell size (" +
                     messageNumber(local_.resolution()) + " m)");
  const double side = std::max(local_.size().x(), local_.size().y());
  if (side + params_.max_range_m > octree_.extent())
    throw InputError("mapping.octree_resolution_m = " + messageNumber(params_.octree_resolution_m) +
                     " m: the octree's key space spans " + messageNumber(octree_.extent()) +
                     " m, less than the map (" + messageNumber(side) + " m) plus max_range_m");
  belief_.addFloatLayer(layers::kElevation);
  const FloatLayer& occupancy = belief_.addFloatLayer(layers::kOccupancy);
  for (int iy = 0; iy < local_.ny(); ++iy)
    for (int ix = 0; ix < local_.nx(); ++ix) {
      Column& col = column(columnOf({ix, iy}));
      col.occupied += isOccupied(occupancy(ix, iy));
      col.undecided += occupancy(ix, iy) != 0.0f;
    }
}

std::vector<MapChange> TerrainMapper::integrate(const LidarScan& scan) {
  const auto t0 = SteadyClock::now();
  last_ = {};
  last_.scans = 1;
  const Eigen::Vector2d& o = belief_.geometry().origin();
  const Eigen::Isometry3d to_local =
      Eigen::Translation3d(-o.x(), -o.y(), 0.0) * scan.sensor_to_world;
  const Eigen::Vector3f origin = to_local.translation().cast<float>();

  cropAndTransform(scan, to_local);
  voxelFilter();
  fuseElevation(origin);
  classifyGround();
  recordHits();
  classifyGround();  // the cells around those that started to stand
  if (scans_ % params_.octree_every_n_scans == 0) integrateOctree(origin);
  projectOccupancy();
  writeElevation();  // after the occupancy: an obstacle's cells get the ground under it
  ++scans_;
  last_.total_ms = msSince(t0);
  return finish();
}

// One pass over the cloud: the range crop, the move into the map's local frame and the
// bin-beyond shift (three passes took twice as long: docs/performance.md, session 13).
//
// Each return is moved hit_depth_m farther from the sensor, horizontally, before it is binned:
// the surface it came from lies within the range noise of it, so a return off an obstacle's face
// (whose cell lies behind the face) would otherwise fall, half the time, into the free cell in
// front of it, which the mosaic would then hold at the face's height and the occupancy would
// mark. On the ground the move is along the surface: the height is that of a point hit_depth_m
// away, a few millimetres off on a slope.
void TerrainMapper::cropAndTransform(const LidarScan& scan, const Eigen::Isometry3d& to_local) {
  const auto t0 = SteadyClock::now();
  const double lo = params_.min_range_m * params_.min_range_m;
  const double hi = params_.max_range_m * params_.max_range_m;
  // The pose is double up to here (the map origin may be a UTM coordinate); the local frame is
  // small enough for float.
  const Eigen::Matrix3f rotation = to_local.linear().cast<float>();
  const Eigen::Vector3f origin = to_local.translation().cast<float>();
  const auto depth = float(params_.hit_depth_m);
  local_cloud_->clear();
  local_cloud_->reserve(scan.cloud.size());
  for (const pcl::PointXYZ& p : scan.cloud) {
    const double r2 = double(p.x) * p.x + double(p.y) * p.y + double(p.z) * p.z;
    if (!(r2 >= lo && r2 <= hi)) continue;  // also drops NaN
    const Eigen::Vector3f ray = rotation * p.getVector3fMap();
    pcl::PointXYZ q(ray.x() + origin.x(), ray.y() + origin.y(), ray.z() + origin.z());
    const float d2 = ray.x() * ray.x() + ray.y() * ray.y();
    if (depth != 0.0f && d2 > 0.0f) {
      const float shift = depth / std::sqrt(d2);
      q.x += shift * ray.x();
      q.y += shift * ray.y();
    }
    local_cloud_->push_back(q);
  }
  last_.points_in = std::int64_t(scan.cloud.size());
  last_.points_in_range = std::int64_t(local_cloud_->size());
  last_.transform_ms = msSince(t0);
}

void TerrainMapper::voxelFilter() {
  const auto t0 = SteadyClock::now();
  filtered_.clear();
  if (!local_cloud_->empty()) {
    // In the map frame, so that voxels (and with voxel_leaf_m equal to the cell size, cells)
    // are the same from scan to scan and every centroid falls in one cell.
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    const auto leaf = float(params_.voxel_leaf_m);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.setInputCloud(local_cloud_);
    grid.filter(filtered_);
  }
  last_.points_filtered = std::int64_t(filtered_.size());
  last_.filter_ms = msSince(t0);
}

void TerrainMapper::fuseElevation(const Eigen::Vector3f& origin) {
  const auto t0 = SteadyClock::now();
  const double a = params_.elevation_noise_sd_m, b = params_.elevation_noise_sd_per_m;
  for (const pcl::PointXYZ& p : filtered_) {
    const std::optional<CellIndex> cell = local_.cellAt({p.x, p.y});
    if (!cell) {
      ++last_.points_off_map;
      continue;
    }
    const double sd = a + b * (p.getVector3fMap() - origin).norm();
    switch (mosaic_.fuse(*cell, p.z, float(sd * sd))) {
      case ElevationMosaic::Fusion::rejected_above:
        ++last_.returns_rejected_above;
        continue;
      case ElevationMosaic::Fusion::reset_below:
        ++last_.returns_reset_below;
        break;
      default:
        break;
    }
    touched_.insert(*cell);
  }
  last_.mosaic_ms = msSince(t0);
  const auto t1 = SteadyClock::now();
  ground_.collectAffected(touched_, params_.elevation_update_threshold_m, ground_moved_);
  touched_.clear();
  last_.ground_ms = msSince(t1);
}

void TerrainMapper::classifyGround() {
  if (ground_moved_.empty()) return;
  const auto t0 = SteadyClock::now();
  ground_.classify(ground_moved_, 0.5 * params_.elevation_update_threshold_m, band_moved_,
                   elevation_cells_);
  last_.ground_cells += std::int64_t(ground_moved_.size());
  ground_moved_.clear();
  last_.ground_ms += msSince(t0);
}

// Only a change beyond the threshold is written, so that the cost update downstream (whose
// work is proportional to the reported region) is not driven by noise-level drift; the mosaic
// keeps the drift and writes it once it adds up.
void TerrainMapper::writeElevation() {
  const auto t0 = SteadyClock::now();
  FloatLayer& elevation = belief_.floatLayer(layers::kElevation);
  const FloatLayer& occupancy = belief_.floatLayer(layers::kOccupancy);
  const double threshold = params_.elevation_update_threshold_m;
  for (const CellIndex& c : elevation_cells_.cells()) {
    const float value = isOccupied(occupancy[c]) ? ground_.groundAround(c) : ground_.elevation(c);
    float& written = elevation[c];
    if (std::isnan(value) ? std::isnan(written) : std::abs(double(value) - written) <= threshold)
      continue;
    written = value;
    elevation_changed_.insert(c);
  }
  last_.elevation_cells_checked = std::int64_t(elevation_cells_.size());
  elevation_cells_.clear();
  last_.ground_ms += msSince(t0);
}

// Returns above the ground go into the per-cell hits. Those more than ground_step_m below the
// band's floor are left out (the ground returns, most of them): they could enter a band only if
// the cell's ground dropped by more than that later. A hit in a voxel that had none may make its
// cell an obstacle without any octree voxel crossing a threshold (the column's voxel was occupied
// already, by a neighbouring cell): its column is re-projected.
void TerrainMapper::recordHits() {
  const auto t0 = SteadyClock::now();
  const double lo = params_.obstacle_min_height_m, hi = params_.obstacle_max_height_m;
  const double margin = params_.ground_step_m;
  const FloatLayer& occupancy = belief_.floatLayer(layers::kOccupancy);
  return_ground_.resize(filtered_.size());
  for (std::size_t i = 0; i < filtered_.size(); ++i) {
    const pcl::PointXYZ& p = filtered_[i];
    return_ground_[i] = kUnknown;
    const std::optional<CellIndex> cell = local_.cellAt({p.x, p.y});
    if (!cell) continue;
    const std::optional<double> g = ground_.bandGround(*cell);
    if (g) return_ground_[i] = float(*g);
    if (g && p.z < *g + lo - margin) continue;
    if (!hits_.insert(octomap::point3d(p.x, p.y, p.z))) continue;
    ++last_.cell_hits_added;
    ground_.hitAdded(*cell, ground_moved_);
    const CellIndex col = columnOf(*cell);
    if (g && !isOccupied(occupancy[*cell]) && !recheck_.contains(col) &&
        hits_.any(*cell, *g + lo, *g + hi))
      recheck_.insert(col);
  }
  last_.hits_ms = msSince(t0);
}

void TerrainMapper::integrateOctree(const Eigen::Vector3f& origin) {
  const auto t0 = SteadyClock::now();
  clearFractions(origin);
  octree_.insert(filtered_, clear_fraction_, origin, update_);
  ++last_.octree_scans;
  last_.octree_free_voxels = std::int64_t(update_.free.size());
  last_.octree_occupied_voxels = std::int64_t(update_.occupied.size());
  last_.octree_ms = msSince(t0);

  const auto t1 = SteadyClock::now();
  auto onMap = [&](const octomap::OcTreeKey& key, CellIndex& col) {
    col = {OccupancyOctree::indexOf(key, 0), OccupancyOctree::indexOf(key, 1)};
    return col.ix >= 0 && col.iy >= 0 && col.ix < columns_nx_ && col.iy < columns_ny_;
  };
  CellIndex col;
  // Only a voxel that crossed a threshold can change a verdict, and only in the band of a cell
  // whose value it could change.
  for (const octomap::OcTreeKey& key : update_.became_occupied) {
    if (!onMap(key, col)) continue;
    const int iz = OccupancyOctree::indexOf(key, 2);
    Column& c = column(col);
    c.top_hit = std::max(c.top_hit, iz);
    if (!recheck_.contains(col) && inBandOf(col, iz, true)) recheck_.insert(col);
  }
  for (const octomap::OcTreeKey& key : update_.became_free)
    if (onMap(key, col) && column(col).undecided > 0 && !recheck_.contains(col) &&
        inBandOf(col, OccupancyOctree::indexOf(key, 2), false))
      recheck_.insert(col);
  last_.projection_ms += msSince(t1);
}

// Height above the ground runs linearly from the sensor's to the return's (exact on a plane);
// a ray is cleared until it sinks below the lowest extent a band voxel can have. Where the
// ground is unknown the whole ray is cleared. Cutting a ray short only forgoes evidence.
void TerrainMapper::clearFractions(const Eigen::Vector3f& origin) {
  clear_fraction_.assign(filtered_.size(), 1.0f);
  const double band_floor = params_.obstacle_min_height_m - 0.5 * octree_.resolution();
  const std::optional<double> under_sensor = groundAt(origin.x(), origin.y());
  if (!under_sensor) return;
  const double a = origin.z() - *under_sensor;
  for (std::size_t i = 0; i < filtered_.size(); ++i) {
    if (std::isnan(return_ground_[i])) continue;
    const double b = filtered_[i].z - return_ground_[i];
    if (b >= band_floor) continue;
    clear_fraction_[i] = a <= band_floor ? 0.0f : float((a - band_floor) / (a - b));
  }
}

std::optional<double> TerrainMapper::groundAt(double x, double y) const {
  const std::optional<CellIndex> c = local_.cellAt({x, y});
  if (!c) return std::nullopt;
  return ground_.bandGround(*c);
}

bool TerrainMapper::inBandOf(CellIndex col, int iz, bool hit) const {
  const FloatLayer& occupancy = belief_.floatLayer(layers::kOccupancy);
  const CellRegion cells = cellsOfColumn(col);
  for (int iy = cells.iy0; iy < cells.iy1; ++iy)
    for (int ix = cells.ix0; ix < cells.ix1; ++ix) {
      const float v = occupancy(ix, iy);
      if (hit ? isOccupied(v) : v == 0.0f) continue;  // nothing this voxel could change
      const std::optional<double> g = hit ? ground_.bandGround({ix, iy}) : clearingGround({ix, iy});
      if (g && iz >= octree_.bandLow(*g + params_.obstacle_min_height_m) &&
          iz <= octree_.bandHigh(*g + params_.obstacle_max_height_m))
        return true;
    }
  return false;
}

void TerrainMapper::projectOccupancy() {
  const auto t0 = SteadyClock::now();
  // A ground estimate that moved moves its cells' bands: re-project where the column has
  // evidence that a band could now include (a hit above the new band's floor, an obstacle).
  for (const CellIndex& c : band_moved_.cells()) {
    const CellIndex col = columnOf(c);
    if (!considered_.insert(col) || recheck_.contains(col)) continue;
    const Column& k = column(col);
    const double g = columnGround(col);
    if (k.occupied > 0 ||
        (!std::isnan(g) && k.top_hit >= octree_.bandLow(g + params_.obstacle_min_height_m)))
      recheck_.insert(col);
  }
  for (const CellIndex& col : recheck_.cells()) recheckColumn(col);
  last_.columns_rechecked = std::int64_t(recheck_.size());
  recheck_.clear();
  considered_.clear();
  band_moved_.clear();
  last_.projection_ms += msSince(t0);
}

// An occupied band makes a cell 1 only if its ground is known and the cell itself returned a
// point in its band: the voxel column spans several cells. Without one the cell keeps its value (no
// free-space evidence either: the voxel is occupied). A free band clears an obstacle only where the
// cell's own surface is level with the terrain around (GroundModel::level): above a boulder's dome
// or a pit's floor the band is free too, and those are obstacles all the same.
void TerrainMapper::recheckColumn(CellIndex col) {
  const FloatLayer& occupancy = belief_.floatLayer(layers::kOccupancy);
  const double min_h = params_.obstacle_min_height_m, max_h = params_.obstacle_max_height_m;
  const CellRegion cells = cellsOfColumn(col);
  // Neighbouring cells mostly share a band: ask the octree once per distinct band.
  int lo = 1, hi = 0;
  BandVerdict verdict = BandVerdict::unknown;
  for (int iy = cells.iy0; iy < cells.iy1; ++iy)
    for (int ix = cells.ix0; ix < cells.ix1; ++ix) {
      const bool known = ground_.bandGround({ix, iy}).has_value();
      const std::optional<double> g = clearingGround({ix, iy});
      if (!g) continue;
      const int band_lo = octree_.bandLow(*g + min_h);
      const int band_hi = octree_.bandHigh(*g + max_h);
      if (band_lo != lo || band_hi != hi) {
        lo = band_lo;
        hi = band_hi;
        verdict = octree_.band(col.ix, col.iy, lo, hi);
      }
      if (verdict == BandVerdict::free) {
        if (!isOccupied(occupancy(ix, iy)) || ground_.level({ix, iy})) setOccupancy({ix, iy}, 0.0f);
      } else if (verdict == BandVerdict::occupied && known &&
                 hits_.any({ix, iy}, *g + min_h, *g + max_h)) {
        setOccupancy({ix, iy}, 1.0f);
      }
    }
}

// Where the ground is unknown the prior may still say where free space would be: a cell there
// returned a lone point at most, so only clearing is at stake, and clearing an obstacle needs its
// surface seen level (GroundModel::level) besides.
std::optional<double> TerrainMapper::clearingGround(CellIndex cell) const {
  if (const std::optional<double> g = ground_.bandGround(cell)) return g;
  const float prior = ground_.prior()[cell];
  if (std::isnan(prior)) return std::nullopt;
  return prior;
}

double TerrainMapper::columnGround(CellIndex col) const {
  double lowest = std::numeric_limits<double>::quiet_NaN();
  const CellRegion cells = cellsOfColumn(col);
  for (int iy = cells.iy0; iy < cells.iy1; ++iy)
    for (int ix = cells.ix0; ix < cells.ix1; ++ix) {
      const std::optional<double> g = ground_.bandGround({ix, iy});
      if (g && !(*g >= lowest)) lowest = *g;
    }
  return lowest;
}

CellRegion TerrainMapper::cellsOfColumn(CellIndex col) const {
  const int k = cells_per_voxel_;
  return {col.ix * k, col.iy * k, std::min((col.ix + 1) * k, local_.nx()),
          std::min((col.iy + 1) * k, local_.ny())};
}

void TerrainMapper::setOccupancy(CellIndex cell, float value) {
  float& current = belief_.floatLayer(layers::kOccupancy)[cell];
  if (current == value) return;  // NaN (unknown) differs from both
  Column& col = column(columnOf(cell));
  col.occupied += isOccupied(value);
  col.occupied -= isOccupied(current);
  col.undecided += value != 0.0f;
  col.undecided -= current != 0.0f;
  current = value;
  occupancy_changed_.insert(cell);
  elevation_cells_.insert(cell);  // an obstacle's cell holds the ground around, not its mosaic
}

std::vector<MapChange> TerrainMapper::observeSoil(
    const std::vector<std::pair<CellIndex, std::int32_t>>& labels) {
  const auto t0 = SteadyClock::now();
  last_ = {};
  if (labels.empty()) return {};
  if (!belief_.hasLabelLayer(layers::kSoilLabel))
    throw InputError("observeSoil: the belief map has no soil_label layer");
  LabelLayer& soil = belief_.labelLayer(layers::kSoilLabel);
  const int kinds = int(soil.legend.size());
  if (kinds == 0) throw InputError("observeSoil: the belief's soil_label layer has no legend");
  // Every observation is checked before any is fused: a bad batch changes nothing.
  for (const auto& [cell, label] : labels) {
    if (!local_.contains(cell))
      throw InputError("observeSoil: cell (" + std::to_string(cell.ix) + ", " +
                       std::to_string(cell.iy) + ") is off the " + std::to_string(local_.nx()) +
                       " x " + std::to_string(local_.ny()) + " map");
    if (label < 0 || label >= kinds)
      throw InputError("observeSoil: label " + std::to_string(label) +
                       " is outside the legend [0, " + std::to_string(kinds - 1) + "]");
  }
  if (!soil_votes_ || soil_votes_->labels() != kinds)
    soil_votes_ = std::make_unique<SoilVotes>(local_.cellCount(), kinds, params_.soil_prior_votes);
  for (const auto& [cell, label] : labels) {
    std::int32_t& current = soil[cell];
    const std::int32_t fused = soil_votes_->vote(local_.linearIndex(cell), label, current);
    if (fused != current) {
      current = fused;
      soil_changed_.insert(cell);
    }
  }
  last_.total_ms = msSince(t0);
  return finish();
}

// One box per layer, or per tile in row-major tile order (deterministic, and the boxes'
// union is the layer's box).
void TerrainMapper::report(const char* layer, CellSet& cells, std::int64_t& count,
                           std::vector<MapChange>& changes) {
  count = std::int64_t(cells.size());
  if (cells.empty()) return;
  const int tile = params_.region_tile_cells;
  if (tile == 0) {
    changes.push_back({layer, cells.bounds()});
  } else {
    std::map<std::pair<int, int>, CellRegion> tiles;
    for (const CellIndex& c : cells.cells()) {
      CellRegion& r = tiles[{c.iy / tile, c.ix / tile}];
      r = r.united(CellRegion::cell(c));
    }
    for (const auto& [key, region] : tiles) changes.push_back({layer, region});
  }
  cells.clear();
}

std::vector<MapChange> TerrainMapper::finish() {
  std::vector<MapChange> changes;
  report(layers::kElevation, elevation_changed_, last_.elevation_cells_changed, changes);
  report(layers::kOccupancy, occupancy_changed_, last_.occupancy_cells_changed, changes);
  report(layers::kSoilLabel, soil_changed_, last_.soil_cells_changed, changes);
  total_.add(last_);
  return changes;
}

}  // namespace tp::perception
