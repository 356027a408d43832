#include "tp/map/terrain_map.hpp"

#include <cmath>

#include "tp/diagnostics.hpp"

namespace tp {

FloatLayer& TerrainMap::addFloatLayer(const std::string& name, float fill) {
  if (labels_.count(name)) throw InputError("layer '" + name + "' already exists as a label layer");
  auto it = floats_.find(name);
  if (it != floats_.end()) return it->second;
  return floats_.emplace(name, FloatLayer(geometry_.nx(), geometry_.ny(), fill)).first->second;
}

LabelLayer& TerrainMap::addLabelLayer(const std::string& name) {
  if (floats_.count(name)) throw InputError("layer '" + name + "' already exists as a float layer");
  auto it = labels_.find(name);
  if (it != labels_.end()) return it->second;
  return labels_.emplace(name, LabelLayer(geometry_.nx(), geometry_.ny())).first->second;
}

std::string TerrainMap::missing(const std::string& name, const char* kind) const {
  return std::string("the map has no ") + kind + " layer '" + name +
         "' (layers: " + joinedNames(layerNames()) + ")";
}

FloatLayer& TerrainMap::floatLayer(const std::string& name) {
  auto it = floats_.find(name);
  if (it == floats_.end()) throw InputError(missing(name, "float"));
  return it->second;
}

const FloatLayer& TerrainMap::floatLayer(const std::string& name) const {
  return const_cast<TerrainMap*>(this)->floatLayer(name);
}

LabelLayer& TerrainMap::labelLayer(const std::string& name) {
  auto it = labels_.find(name);
  if (it == labels_.end()) throw InputError(missing(name, "label"));
  return it->second;
}

const LabelLayer& TerrainMap::labelLayer(const std::string& name) const {
  return const_cast<TerrainMap*>(this)->labelLayer(name);
}

std::vector<std::string> TerrainMap::layerNames() const {
  std::vector<std::string> names;
  for (const auto& [n, _] : floats_) names.push_back(n);
  for (const auto& [n, _] : labels_) names.push_back(n);
  std::sort(names.begin(), names.end());
  return names;
}

void TerrainMap::removeLayer(const std::string& name) {
  floats_.erase(name);
  labels_.erase(name);
  dirty_.erase(name);
}

double TerrainMap::sampleBilinear(const std::string& layer, const Eigen::Vector2d& p) const {
  return sampleBilinear(floatLayer(layer), geometry_, p);
}

double TerrainMap::sampleBilinear(const FloatLayer& layer, const GridGeometry& g,
                                  const Eigen::Vector2d& p) {
  if (!p.allFinite() || !g.containsWorld(p)) return NAN;
  // Continuous index relative to cell centres; held constant in the outer half cell.
  const double inv = g.inverseResolution();
  const double u = std::clamp((p.x() - g.origin().x()) * inv - 0.5, 0.0, g.nx() - 1.0);
  const double v = std::clamp((p.y() - g.origin().y()) * inv - 0.5, 0.0, g.ny() - 1.0);
  const int i0 = std::min(int(u), g.nx() - 1), j0 = std::min(int(v), g.ny() - 1);
  const int i1 = std::min(i0 + 1, g.nx() - 1), j1 = std::min(j0 + 1, g.ny() - 1);
  const double fu = u - i0, fv = v - j0;
  const double h00 = layer(i0, j0), h10 = layer(i1, j0), h01 = layer(i0, j1), h11 = layer(i1, j1);
  return (h00 * (1 - fu) + h10 * fu) * (1 - fv) + (h01 * (1 - fu) + h11 * fu) * fv;
}

void TerrainMap::markDirty(const std::string& layer, const CellRegion& region) {
  const CellRegion r = geometry_.clip(region);
  if (!r.empty()) dirty_[layer].add(r);
}

void TerrainMap::markDirty(const std::string& layer, const RegionSet& regions) {
  for (const CellRegion& r : regions.regions()) markDirty(layer, r);
}

RegionSet TerrainMap::dirty(const std::string& layer) const {
  auto it = dirty_.find(layer);
  return it == dirty_.end() ? RegionSet{} : it->second;
}

void TerrainMap::clearDirty(const std::string& layer) { dirty_.erase(layer); }

}  // namespace tp
