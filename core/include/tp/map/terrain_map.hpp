#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "tp/map/grid_geometry.hpp"
#include "tp/map/layer.hpp"
#include "tp/map/region_set.hpp"

namespace tp {

// Standard layer names (SPEC §2). Plugins may add their own.
namespace layers {
inline constexpr const char* kElevation = "elevation";
inline constexpr const char* kSoilLabel = "soil_label";
inline constexpr const char* kOccupancy = "occupancy";  // 1 occupied, 0 free, NaN unknown
inline constexpr const char* kCSoil = "c_soil";
inline constexpr const char* kCSoilUcb = "c_soil_ucb";
inline constexpr const char* kCSlope = "c_slope";
inline constexpr const char* kCTotal = "c_total";
}  // namespace layers

// Named layers over one geometry (after grid_map's GridMap), with a per-layer dirty region so
// that consumers recompute only what changed. The map owns its layers; views and accessors
// never copy a layer.
class TerrainMap {
 public:
  TerrainMap() = default;
  explicit TerrainMap(GridGeometry geometry) : geometry_(geometry) {}

  const GridGeometry& geometry() const { return geometry_; }
  // The coordinate reference system as WKT ("" = a local metric frame), kept for GeoTIFF output.
  const std::string& crsWkt() const { return crs_wkt_; }
  void setCrsWkt(std::string wkt) { crs_wkt_ = std::move(wkt); }

  // Creates the layer (filled with `fill`) or returns the existing one.
  FloatLayer& addFloatLayer(const std::string& name, float fill = kUnknown);
  LabelLayer& addLabelLayer(const std::string& name);
  bool hasFloatLayer(const std::string& name) const { return floats_.count(name) != 0; }
  bool hasLabelLayer(const std::string& name) const { return labels_.count(name) != 0; }
  bool hasLayer(const std::string& name) const {
    return hasFloatLayer(name) || hasLabelLayer(name);
  }
  // Throw InputError naming the missing layer and the layers that exist.
  FloatLayer& floatLayer(const std::string& name);
  const FloatLayer& floatLayer(const std::string& name) const;
  LabelLayer& labelLayer(const std::string& name);
  const LabelLayer& labelLayer(const std::string& name) const;
  std::vector<std::string> layerNames() const;  // sorted
  void removeLayer(const std::string& name);

  // Bilinear interpolation between cell centres; inside the outer half cell the edge value is
  // held. NaN off the map or where a contributing cell is NaN (unknown stays unknown).
  // Interpolated in double: a float result would cost 1e-7 of relative slope precision.
  double sampleBilinear(const std::string& layer, const Eigen::Vector2d& p) const;
  static double sampleBilinear(const FloatLayer& layer, const GridGeometry& g,
                               const Eigen::Vector2d& p);

  // Dirty regions: what changed since a consumer last cleared it, as a few rectangles.
  void markDirty(const std::string& layer, const CellRegion& region);
  void markDirty(const std::string& layer, const RegionSet& regions);
  RegionSet dirty(const std::string& layer) const;
  void clearDirty(const std::string& layer);

 private:
  std::string missing(const std::string& name, const char* kind) const;

  GridGeometry geometry_;
  std::string crs_wkt_;
  std::map<std::string, FloatLayer> floats_;
  std::map<std::string, LabelLayer> labels_;
  std::map<std::string, RegionSet> dirty_;
};

}  // namespace tp
