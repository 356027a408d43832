#include "sim_world.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "grid_components.hpp"
#include "sim_random.hpp"

namespace tp::sim {

namespace {

void requireKnown(const FloatLayer& layer, const char* name) {
  const auto unknown = std::count_if(layer.data().begin(), layer.data().end(),
                                     [](float v) { return !std::isfinite(v); });
  if (unknown != 0)
    throw InputError("true world: layer '" + std::string(name) + "' has " +
                     std::to_string(unknown) + " unknown (NaN or infinite) cells; the truth " +
                     "must be known everywhere");
}

// The nominal parameters of every label value that occurs, in legend order.
std::vector<const SoilTableEntry*> nominalPerLabel(const LabelLayer& soil, const SoilTable& table) {
  const std::set<std::int32_t> used(soil.data().begin(), soil.data().end());
  std::vector<const SoilTableEntry*> out(soil.legend.size(), nullptr);
  for (std::int32_t v : used) {
    if (v == kUnknownLabel)
      throw InputError(
          "true world: soil_label has unknown (-1) cells; the truth must be known "
          "everywhere");
    if (v < 0 || std::size_t(v) >= soil.legend.size())
      throw InputError("true world: soil_label has cells with value " + std::to_string(v) +
                       ", which its legend (" + std::to_string(soil.legend.size()) +
                       " labels) does not name");
    const auto it = table.find(soil.legend[std::size_t(v)]);
    if (it == table.end()) {
      std::string known;
      for (const auto& [name, _] : table) known += (known.empty() ? "" : ", ") + name;
      throw InputError("true world: soil label '" + soil.legend[std::size_t(v)] +
                       "' of the map is not in the soil table (labels there: " + known + ")");
    }
    out[std::size_t(v)] = &it->second;
  }
  return out;
}

void checkMargin(const SoilMargin& m, const std::vector<const SoilTableEntry*>& used,
                 const std::vector<std::string>& legend) {
  for (double v : {m.k_c, m.k_phi, m.n})
    if (!(v >= 0.0 && v <= 0.99))
      throw InputError("world.soil_margin: " + std::to_string(v) + " must be in [0, 0.99] (1)");
  for (std::size_t v = 0; v < used.size(); ++v)
    if (used[v] && used[v]->nominal.n * (1.0 + m.n) >= 2.0)
      throw InputError("world.soil_margin: n margin " + std::to_string(m.n) + " takes soil '" +
                       legend[v] + "' (n = " + std::to_string(used[v]->nominal.n) +
                       ") to n >= 2; allowed for it: < " +
                       std::to_string(2.0 / used[v]->nominal.n - 1.0));
}

double inBox(double nominal, double margin, std::mt19937_64& rng) {
  return nominal * (1.0 + margin * (2.0 * unitDraw(rng) - 1.0));
}

// One draw of three numbers per patch, patches in their (row-major) id order.
std::vector<BekkerParams> drawPatchSoil(const GridComponents& patches, const LabelLayer& soil,
                                        const std::vector<const SoilTableEntry*>& nominal,
                                        const SoilMargin& m, std::uint64_t seed) {
  std::vector<std::int32_t> label_of_patch(std::size_t(patches.count), 0);
  for (std::size_t c = 0; c < patches.id.size(); ++c)
    label_of_patch[std::size_t(patches.id[c])] = soil.data()[c];
  std::mt19937_64 rng(streamSeed(seed, kSoilTruthStream));
  std::vector<BekkerParams> out;
  out.reserve(label_of_patch.size());
  for (std::int32_t label : label_of_patch) {
    const BekkerParams& n = nominal[std::size_t(label)]->nominal;
    const double k_c = inBox(n.k_c, m.k_c, rng), k_phi = inBox(n.k_phi, m.k_phi, rng);
    out.push_back({k_c, k_phi, inBox(n.n, m.n, rng)});
  }
  return out;
}

void addTrueSoilLayers(TerrainMap& map, const std::vector<std::int32_t>& patch_of_cell,
                       const std::vector<BekkerParams>& patch_soil) {
  std::vector<float>& k_c = map.addFloatLayer(tp::layers::kTrueKc).data();
  std::vector<float>& k_phi = map.addFloatLayer(tp::layers::kTrueKphi).data();
  std::vector<float>& n = map.addFloatLayer(tp::layers::kTrueN).data();
  for (std::size_t c = 0; c < patch_of_cell.size(); ++c) {
    const BekkerParams& s = patch_soil[std::size_t(patch_of_cell[c])];
    k_c[c] = float(s.k_c);
    k_phi[c] = float(s.k_phi);
    n[c] = float(s.n);
  }
}

void addObstacleHeight(TerrainMap& map, double height) {
  if (map.hasFloatLayer(tp::layers::kObstacleHeight)) {
    requireKnown(map.floatLayer(tp::layers::kObstacleHeight), tp::layers::kObstacleHeight);
    return;
  }
  const std::vector<float>& occ = map.floatLayer(tp::layers::kOccupancy).data();
  std::vector<float>& h = map.addFloatLayer(tp::layers::kObstacleHeight, 0.0f).data();
  for (std::size_t c = 0; c < occ.size(); ++c) h[c] = occ[c] >= 0.5f ? float(height) : 0.0f;
}

void addSurface(TerrainMap& map) {
  const std::vector<float>& z = map.floatLayer(tp::layers::kElevation).data();
  const std::vector<float>& h = map.floatLayer(tp::layers::kObstacleHeight).data();
  std::vector<float>& s = map.addFloatLayer(tp::layers::kSurface).data();
  for (std::size_t c = 0; c < z.size(); ++c) s[c] = z[c] + h[c];
}

}  // namespace

SimWorld::SimWorld(TerrainMap truth, const SoilTable& table, const WorldParams& params,
                   std::uint64_t seed, std::vector<SyntheticObstacle> obstacles)
    : map_(std::move(truth)), obstacles_(std::move(obstacles)) {
  requireKnown(map_.floatLayer(tp::layers::kElevation), tp::layers::kElevation);
  requireKnown(map_.floatLayer(tp::layers::kOccupancy), tp::layers::kOccupancy);
  const LabelLayer& soil = map_.labelLayer(tp::layers::kSoilLabel);
  const std::vector<const SoilTableEntry*> nominal = nominalPerLabel(soil, table);
  checkMargin(params.soil_margin, nominal, soil.legend);
  if (!(params.obstacle_height_m >= 0.0 && params.obstacle_height_m <= 100.0))
    throw InputError("world.obstacle_height_m: " + std::to_string(params.obstacle_height_m) +
                     " m must be in [0, 100] m");

  const GridComponents patches = soilPatches(soil);
  patch_soil_ = drawPatchSoil(patches, soil, nominal, params.soil_margin, seed);
  patch_of_cell_ = patches.id;
  addTrueSoilLayers(map_, patch_of_cell_, patch_soil_);
  addObstacleHeight(map_, params.obstacle_height_m);
  addSurface(map_);
}

SimWorld SimWorld::create(TerrainMap truth, const WorldParams& params, std::uint64_t run_seed,
                          std::vector<SyntheticObstacle> obstacles) {
  return SimWorld(std::move(truth), readSoilTable(params.soil_table), params,
                  params.seedFor(run_seed), std::move(obstacles));
}

std::optional<BekkerParams> SimWorld::soilAt(const Eigen::Vector2d& p) const {
  const auto cell = geometry().cellAt(p);
  if (!cell) return std::nullopt;
  return patch_soil_[std::size_t(patch_of_cell_[geometry().linearIndex(*cell)])];
}

}  // namespace tp::sim
