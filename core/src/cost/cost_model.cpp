#include "tp/cost/cost_model.hpp"

#include <cmath>
#include <set>

#include "tp/diagnostics.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp {

namespace {

// Kahn's algorithm over "writer of L before reader of L"; ties keep config order so that the
// run order is deterministic and predictable.
std::vector<std::size_t> dependencyOrder(const std::vector<CostTermInstance>& terms,
                                         const std::vector<CostTermLayers>& layers,
                                         const TerrainMap& map) {
  std::map<std::string, std::size_t> writer;
  for (std::size_t i = 0; i < terms.size(); ++i)
    for (const auto& w : layers[i].writes) {
      auto [it, fresh] = writer.emplace(w, i);
      if (!fresh)
        throw InputError("cost terms '" + terms[it->second].name + "' and '" + terms[i].name +
                         "' both write layer '" + w + "'");
    }
  std::vector<std::set<std::size_t>> deps(terms.size());
  for (std::size_t i = 0; i < terms.size(); ++i)
    for (const auto& r : layers[i].reads) {
      auto it = writer.find(r);
      if (it != writer.end() && it->second != i)
        deps[i].insert(it->second);
      else if (it == writer.end() && !map.hasLayer(r))
        throw InputError("cost term '" + terms[i].name + "' reads layer '" + r +
                         "', which neither the map nor another cost term provides (map layers: " +
                         joinedNames(map.layerNames()) + ")");
    }
  std::vector<std::size_t> order;
  std::vector<bool> done(terms.size(), false);
  while (order.size() < terms.size()) {
    bool progressed = false;
    for (std::size_t i = 0; i < terms.size(); ++i) {
      if (done[i]) continue;
      bool ready = true;
      for (auto d : deps[i]) ready = ready && done[d];
      if (!ready) continue;
      order.push_back(i), done[i] = true, progressed = true;
      break;
    }
    if (!progressed) {
      std::vector<std::string> stuck;
      for (std::size_t i = 0; i < terms.size(); ++i)
        if (!done[i]) stuck.push_back(terms[i].name);
      throw InputError("cost terms depend on each other in a cycle: " + joinedNames(stuck));
    }
  }
  return order;
}

}  // namespace

CostModel::CostModel(std::vector<CostTermInstance> terms, const TerrainMap& map,
                     FusionParams fusion)
    : fusion_(fusion) {
  std::vector<CostTermLayers> layers;
  for (const auto& t : terms) layers.push_back(t.term->layers());
  for (std::size_t i : dependencyOrder(terms, layers, map)) {
    terms_.push_back(terms[i]);
    layers_.push_back(layers[i]);
  }
}

std::vector<std::string> CostModel::lethalLayers() const {
  std::vector<std::string> out;
  for (const auto& l : layers_)
    if (!l.lethal.empty()) out.push_back(l.lethal);
  return out;
}

std::vector<const CostTermInstance*> CostModel::rasterTerms() const {
  std::vector<const CostTermInstance*> out;
  for (std::size_t i = 0; i < terms_.size(); ++i)
    if (!terms_[i].term->isPoseTerm() && !layers_[i].cost.empty()) out.push_back(&terms_[i]);
  return out;
}

std::vector<const CostTermInstance*> CostModel::poseTerms() const {
  std::vector<const CostTermInstance*> out;
  for (const auto& t : terms_)
    if (t.term->isPoseTerm()) out.push_back(&t);
  return out;
}

namespace {
struct FusionInput {
  const FloatLayer* cost;
  float weight;
};

// The weighted sum of the known inputs of one cell.
float knownSum(const std::vector<FusionInput>& inputs, int ix, int iy) {
  float sum = 0.0f;
  for (const auto& in : inputs) {
    const float v = (*in.cost)(ix, iy);
    sum += std::isnan(v) ? 0.0f : in.weight * v;
  }
  return sum;
}
}  // namespace

void CostModel::fuse(TerrainMap& map, const CellRegion& region) const {
  using Input = FusionInput;
  std::vector<Input> costs;
  std::vector<const FloatLayer*> lethal;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    if (!layers_[i].cost.empty() && !terms_[i].term->isPoseTerm())
      costs.push_back({&map.floatLayer(layers_[i].cost), float(terms_[i].fuse_weight)});
    if (!layers_[i].lethal.empty()) lethal.push_back(&map.floatLayer(layers_[i].lethal));
  }
  FloatLayer& total = map.addFloatLayer(layers::kCTotal, 0.0f);
  FloatLayer& mask = map.addFloatLayer(kLethalLayer, 0.0f);
  const float c_high = float(fusion_.c_high), unknown_cost = float(fusion_.unknown_cost);
  const FloatLayer* occupancy =
      map.hasFloatLayer(layers::kOccupancy) ? &map.floatLayer(layers::kOccupancy) : nullptr;
  const int x0 = region.ix0, n = region.width();
  // Row by row, one input at a time: branch-free loops the compiler vectorises. A NaN input
  // propagates into the sum and is resolved per cell afterwards (unknown cells are rare).
  for (int iy = region.iy0; iy < region.iy1; ++iy) {
    float* t = total.row(iy) + x0;
    float* m = mask.row(iy) + x0;
    std::fill(t, t + n, 0.0f);
    std::fill(m, m + n, 0.0f);
    for (const Input& in : costs) {
      const float* c = in.cost->row(iy) + x0;
      for (int i = 0; i < n; ++i) t[i] += in.weight * c[i];
    }
    for (const FloatLayer* l : lethal) {
      const float* d = l->row(iy) + x0;
      for (int i = 0; i < n; ++i) m[i] = std::max(m[i], d[i]);
    }
    for (int i = 0; i < n; ++i) {
      if (std::isnan(t[i])) t[i] = std::max(knownSum(costs, x0 + i, iy), unknown_cost);
      m[i] = (m[i] > 0.5f || t[i] >= c_high) ? 1.0f : 0.0f;
    }
    if (occupancy) {
      const float* occ = occupancy->row(iy) + x0;
      for (int i = 0; i < n; ++i) {
        const bool obstacle = occ[i] > 0.5f;
        t[i] = obstacle ? INFINITY : t[i];
        m[i] = obstacle ? 1.0f : m[i];
      }
    }
  }
}

RegionChanges CostModel::update(TerrainMap& map) {
  RegionChanges changed;
  std::set<std::string> consumed;
  RegionSet fused = map.dirty(layers::kOccupancy);
  consumed.insert(layers::kOccupancy);
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const CostTermLayers& l = layers_[i];
    RegionSet in;
    for (const auto& r : l.reads) in.add(map.dirty(r)), consumed.insert(r);
    if (in.empty()) continue;
    const RegionSet regions = in.grown(terms_[i].term->reach(), map.geometry().full());
    try {
      for (const CellRegion& region : regions.regions()) terms_[i].term->update(map, region);
    } catch (const std::exception& e) {
      // The layers are half-written now: the caller must not plan on them (it stops).
      throw PluginError("cost term '" + terms_[i].name + "' update failed: " + e.what());
    } catch (...) {
      throw PluginError("cost term '" + terms_[i].name +
                        "' update failed: a non-standard exception");
    }
    for (const auto& w : l.writes) {
      map.markDirty(w, regions);  // downstream terms see it in this same pass
      changed[w].add(regions);
      consumed.insert(w);
    }
    fused.add(regions);
  }
  if (!fused.empty()) {
    for (const CellRegion& region : fused.regions()) fuse(map, region);
    changed[layers::kCTotal] = fused;
    changed[kLethalLayer] = fused;
  }
  for (const auto& name : consumed) map.clearDirty(name);
  for (const auto& t : terms_) t.term->bindMap(map);
  return changed;
}

RegionChanges CostModel::updateAll(TerrainMap& map) {
  for (const auto& l : layers_)
    for (const auto& r : l.reads) map.markDirty(r, map.geometry().full());
  map.markDirty(layers::kOccupancy, map.geometry().full());
  return update(map);
}

}  // namespace tp
