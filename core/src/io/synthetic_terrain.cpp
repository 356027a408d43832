#include "tp/io/synthetic_terrain.hpp"

#include <libnoise/noise.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <thread>

#include "tp/diagnostics.hpp"

namespace tp {

namespace {

constexpr std::size_t kMaxCells = std::size_t(1) << 28;

// Independent streams from one seed (splitmix64: every bit of the seed reaches every stream).
std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// [0, 1) from the top 53 bits: exact and identical on every standard library, unlike
// std::uniform_real_distribution.
double unitDraw(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

void check(bool ok, const std::string& what) {
  if (!ok) throw InputError("synthetic terrain: " + what);
}

noise::module::Perlin perlin(std::uint64_t seed, int octaves, double persistence,
                             double wavelength) {
  noise::module::Perlin p;
  p.SetSeed(int(std::uint32_t(seed)));  // libnoise seeds are int; the low 32 bits suffice
  p.SetOctaveCount(octaves);
  p.SetPersistence(persistence);
  p.SetFrequency(1.0 / wavelength);
  return p;
}

// The field at every cell centre, in world coordinates, so that maps with different origins
// are windows onto one world. Rows are independent, so two threads split them.
std::vector<float> sampleField(const noise::module::Perlin& field, const GridGeometry& g) {
  std::vector<float> out(g.cellCount());
  // Off the integer lattice, where gradient noise is zero in every octave.
  constexpr double kZ = 0.5;
  auto rows = [&](int iy0, int iy1) {
    for (int iy = iy0; iy < iy1; ++iy) {
      const double y = g.origin().y() + (iy + 0.5) * g.resolution();
      float* row = out.data() + std::size_t(iy) * g.nx();
      for (int ix = 0; ix < g.nx(); ++ix)
        row[ix] = float(field.GetValue(g.origin().x() + (ix + 0.5) * g.resolution(), y, kZ));
    }
  };
  const int threads = int(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
  if (threads == 1 || g.cellCount() < 65536) {
    rows(0, g.ny());
    return out;
  }
  std::vector<std::jthread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back(rows, g.ny() * t / threads, g.ny() * (t + 1) / threads);
  return out;  // the jthreads join as `pool` goes out of scope, before `out` is returned
}

// Cuts the field at the cumulative fractions: label i where thresholds[i-1] <= v < thresholds[i].
void segmentSoil(const std::vector<float>& field, const std::vector<double>& fractions,
                 LabelLayer& labels) {
  std::vector<float> sorted = field;
  std::vector<float> thresholds;
  double cumulative = 0.0;
  auto begin = sorted.begin();
  for (std::size_t i = 0; i + 1 < fractions.size(); ++i) {
    cumulative += fractions[i];
    const auto rank = std::size_t(std::llround(cumulative * double(sorted.size())));
    auto nth = sorted.begin() + std::ptrdiff_t(std::min(rank, sorted.size() - 1));
    if (nth >= begin) std::nth_element(begin, nth, sorted.end());  // ranks only grow
    begin = nth;
    thresholds.push_back(rank >= sorted.size() ? std::numeric_limits<float>::infinity() : *nth);
  }
  std::vector<std::int32_t>& out = labels.data();
  for (std::size_t c = 0; c < field.size(); ++c)
    out[c] = std::int32_t(std::upper_bound(thresholds.begin(), thresholds.end(), field[c]) -
                          thresholds.begin());
}

// Marks the cells whose centre lies in the disc; a disc smaller than a cell marks the cell under
// its centre, so that every post is visible. Returns the number of newly occupied cells.
std::size_t stampDisc(FloatLayer& occ, const GridGeometry& g, Eigen::Vector2d c, double r) {
  std::size_t added = 0;
  auto mark = [&](int ix, int iy) {
    float& v = occ(ix, iy);
    if (v == 0.0f) ++added;
    v = 1.0f;
  };
  const CellRegion box = g.regionOf(c - Eigen::Vector2d(r, r), c + Eigen::Vector2d(r, r));
  bool any = false;
  for (int iy = box.iy0; iy < box.iy1; ++iy)
    for (int ix = box.ix0; ix < box.ix1; ++ix)
      if ((g.cellCenter({ix, iy}) - c).squaredNorm() <= r * r) {
        mark(ix, iy);
        any = true;
      }
  if (!any)
    if (auto cell = g.cellAt(c)) mark(cell->ix, cell->iy);
  return added;
}

void placeObstacles(const SyntheticTerrainParams& p, const GridGeometry& g, FloatLayer& occ) {
  std::mt19937_64 rng(streamSeed(p.seed, 2));
  const auto target = std::size_t(std::llround(p.obstacle_density * double(g.cellCount())));
  const Eigen::Vector2d size = g.size();
  // Overlaps make later discs add fewer cells; the cap only stops a pathological loop.
  const std::size_t max_discs = 1000 + 100 * target;
  std::size_t occupied = 0;
  for (std::size_t n = 0; occupied < target && n < max_discs; ++n) {
    const double x = unitDraw(rng), y = unitDraw(rng), u = unitDraw(rng);
    const Eigen::Vector2d c = g.origin() + Eigen::Vector2d(x * size.x(), y * size.y());
    const double r =
        p.obstacle_radius_min_m + u * (p.obstacle_radius_max_m - p.obstacle_radius_min_m);
    occupied += stampDisc(occ, g, c, r);
  }
}

}  // namespace

void validateSyntheticTerrainParams(const SyntheticTerrainParams& p) {
  check(p.cells_x >= 1 && p.cells_y >= 1, "cells_x and cells_y must be >= 1");
  check(std::size_t(p.cells_x) * std::size_t(p.cells_y) <= kMaxCells,
        "cells_x * cells_y must be <= 2^28");
  check(std::isfinite(p.resolution_m) && p.resolution_m > 0, "resolution_m must be > 0 m");
  check(p.origin.allFinite(), "origin must be finite");
  check(p.octaves >= 1 && p.octaves <= 16, "octaves must be in [1, 16]");
  check(p.persistence > 0 && p.persistence <= 1, "persistence must be in (0, 1]");
  check(std::isfinite(p.wavelength_m) && p.wavelength_m > 0, "wavelength_m must be > 0 m");
  check(std::isfinite(p.amplitude_m) && p.amplitude_m >= 0, "amplitude_m must be >= 0 m");
  check(std::isfinite(p.soil_wavelength_m) && p.soil_wavelength_m > 0,
        "soil_wavelength_m must be > 0 m");
  check(p.soil_correlation >= -1 && p.soil_correlation <= 1, "soil_correlation must be in [-1, 1]");
  check(!p.soil_labels.empty(), "soil_labels must name at least one label");
  check(std::set<std::string>(p.soil_labels.begin(), p.soil_labels.end()).size() ==
            p.soil_labels.size(),
        "soil_labels must not repeat a label");
  check(p.soil_fractions.size() == p.soil_labels.size(),
        "soil_fractions must have one entry per soil label (" +
            std::to_string(p.soil_labels.size()) + "), got " +
            std::to_string(p.soil_fractions.size()));
  double sum = 0.0;
  for (double f : p.soil_fractions) {
    check(f >= 0 && f <= 1, "soil_fractions must each be in [0, 1]");
    sum += f;
  }
  check(std::abs(sum - 1.0) <= 1e-6,
        "soil_fractions must sum to 1 (+-1e-6), got " + std::to_string(sum));
  check(p.obstacle_density >= 0 && p.obstacle_density <= 0.5,
        "obstacle_density must be in [0, 0.5]");
  check(p.obstacle_radius_min_m > 0 && p.obstacle_radius_min_m <= p.obstacle_radius_max_m &&
            std::isfinite(p.obstacle_radius_max_m),
        "obstacle radii must satisfy 0 < obstacle_radius_min_m <= obstacle_radius_max_m");
}

TerrainMap generateSyntheticTerrain(const SyntheticTerrainParams& p) {
  validateSyntheticTerrainParams(p);
  const GridGeometry g(p.origin, p.resolution_m, p.cells_x, p.cells_y);
  TerrainMap map(g);

  const std::vector<float> terrain =
      sampleField(perlin(streamSeed(p.seed, 0), p.octaves, p.persistence, p.wavelength_m), g);
  FloatLayer& elevation = map.addFloatLayer(layers::kElevation);
  std::transform(terrain.begin(), terrain.end(), elevation.data().begin(),
                 [&](float v) { return float(p.amplitude_m * v); });

  // Soil patches are smoother than the ground: three octaves are enough for their outlines.
  std::vector<float> soil = sampleField(
      perlin(streamSeed(p.seed, 1), std::min(p.octaves, 3), p.persistence, p.soil_wavelength_m), g);
  if (p.soil_correlation != 0.0) {
    const double a = p.soil_correlation, b = std::sqrt(1.0 - a * a);
    for (std::size_t c = 0; c < soil.size(); ++c) soil[c] = float(a * terrain[c] + b * soil[c]);
  }
  LabelLayer& labels = map.addLabelLayer(layers::kSoilLabel);
  labels.legend = p.soil_labels;
  segmentSoil(soil, p.soil_fractions, labels);

  placeObstacles(p, g, map.addFloatLayer(layers::kOccupancy, 0.0f));
  return map;
}

}  // namespace tp
