#include "tp/io/synthetic_terrain.hpp"

#include <libnoise/noise.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <thread>

#include "tp/diagnostics.hpp"
#include "tp/geometry/grid_crossings.hpp"
#include "tp/io/map_source.hpp"
#include "tp/random/portable_draws.hpp"

namespace tp {

namespace {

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

// Visits the cells whose centre lies in the disc with their squared distance from its centre; a
// disc that holds no cell centre visits the cell under its centre (at distance 0), so that
// every post is visible.
template <class F>
void forEachCellInDisc(const GridGeometry& g, Eigen::Vector2d c, double r, F&& visit) {
  const CellRegion box = g.regionOf(c - Eigen::Vector2d(r, r), c + Eigen::Vector2d(r, r));
  bool any = false;
  for (int iy = box.iy0; iy < box.iy1; ++iy)
    for (int ix = box.ix0; ix < box.ix1; ++ix)
      if (const double d2 = (g.cellCenter({ix, iy}) - c).squaredNorm(); d2 <= r * r) {
        visit(ix, iy, d2);
        any = true;
      }
  if (!any)
    if (auto cell = g.cellAt(c)) visit(cell->ix, cell->iy, 0.0);
}

// Visits every cell the segment's centre line passes through (so that a fence thinner than a
// cell has no gaps) and every cell whose centre lies within `half_width` of the segment. A cell
// may be visited twice.
template <class F>
void forEachCellOnSegment(const GridGeometry& g, Eigen::Vector2d a, Eigen::Vector2d b,
                          double half_width, F&& visit) {
  const Eigen::Vector2d d = b - a;
  const double length = d.norm();
  std::vector<double> t{0.0, length};
  if (length > 0.0)
    appendGridCrossings({a.x(), a.y(), std::atan2(d.y(), d.x())}, 0.0, length, g, t);
  std::sort(t.begin(), t.end());
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double mid = 0.5 * (t[i] + t[i + 1]);
    if (auto cell = g.cellAt(length > 0.0 ? Eigen::Vector2d(a + d * (mid / length)) : a))
      visit(cell->ix, cell->iy);
  }
  const Eigen::Vector2d w(half_width, half_width);
  const CellRegion box = g.regionOf(a.cwiseMin(b) - w, a.cwiseMax(b) + w);
  const double len2 = d.squaredNorm();
  for (int iy = box.iy0; iy < box.iy1; ++iy)
    for (int ix = box.ix0; ix < box.ix1; ++ix) {
      const Eigen::Vector2d p = g.cellCenter({ix, iy}) - a;
      const double s = len2 > 0.0 ? std::clamp(p.dot(d) / len2, 0.0, 1.0) : 0.0;
      if ((p - s * d).squaredNorm() <= half_width * half_width) visit(ix, iy);
    }
}

// Marks the cells whose centre lies in the disc (see forEachCellInDisc). Returns the number of
// newly occupied cells.
std::size_t stampDisc(FloatLayer& occ, const GridGeometry& g, Eigen::Vector2d c, double r) {
  std::size_t added = 0;
  forEachCellInDisc(g, c, r, [&](int ix, int iy, double) {
    float& v = occ(ix, iy);
    if (v == 0.0f) ++added;
    v = 1.0f;
  });
  return added;
}

// The original model: discs until the density is reached. Its draws are pinned by tests and
// by every benchmark world made so far; do not change their order.
void placeDiscs(const SyntheticTerrainParams& p, const GridGeometry& g, FloatLayer& occ,
                std::vector<SyntheticObstacle>& obstacles) {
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
    const std::size_t added = stampDisc(occ, g, c, r);
    occupied += added;
    obstacles.push_back(
        {ObstacleKind::disc, c, c, c, r, std::numeric_limits<double>::quiet_NaN(), added});
  }
}

// ---- the obstacle mix ----

// Depressions are flat-bottomed with walls over this outer fraction of the radius: steep
// (a 0.5 m pit of 0.3 m depth has walls of mean slope 2) but not a cliff a DEM cannot hold.
constexpr double kDepressionWallFraction = 0.3;

double drawIn(const SizeRange& r, std::mt19937_64& rng) {
  return r.min + unitDraw(rng) * (r.max - r.min);
}

SyntheticObstacle drawObstacle(ObstacleKind kind, const SyntheticTerrainParams& p,
                               const GridGeometry& g, std::mt19937_64& rng) {
  const double x = unitDraw(rng), y = unitDraw(rng);
  SyntheticObstacle o;
  o.kind = kind;
  o.center = g.origin() + Eigen::Vector2d(x * g.size().x(), y * g.size().y());
  o.end_a = o.end_b = o.center;
  switch (kind) {
    case ObstacleKind::post:
      o.radius_m = drawIn(p.post_radius_m, rng);
      o.height_m = drawIn(p.post_height_m, rng);
      break;
    case ObstacleKind::boulder:
      o.radius_m = drawIn(p.boulder_radius_m, rng);
      o.height_m = drawIn(p.boulder_height_m, rng);
      break;
    case ObstacleKind::fence: {
      const double half = 0.5 * drawIn(p.fence_length_m, rng), angle = M_PI * unitDraw(rng);
      const Eigen::Vector2d axis(half * std::cos(angle), half * std::sin(angle));
      o.end_a = o.center - axis;
      o.end_b = o.center + axis;
      o.radius_m = 0.5 * p.fence_thickness_m;
      o.height_m = p.fence_height_m;
      break;
    }
    case ObstacleKind::depression:
      o.radius_m = drawIn(p.depression_radius_m, rng);
      o.height_m = -drawIn(p.depression_depth_m, rng);
      break;
    case ObstacleKind::disc:
      break;
  }
  return o;
}

// Depth below the ground at distance^2 d2 from a pit's centre: flat bottom, cosine wall.
double pitDepth(const SyntheticObstacle& pit, double d2) {
  const double depth = -pit.height_m, r = pit.radius_m;
  const double inner = (1.0 - kDepressionWallFraction) * r, rho = std::sqrt(d2);
  if (rho <= inner) return depth;
  return 0.5 * depth * (1.0 + std::cos(M_PI * std::min(1.0, (rho - inner) / (r - inner))));
}

// Where the mix writes: occupancy, the height above the ground, and the depth carved out of
// the elevation. Overlapping obstacles keep the highest top and the deepest pit, so the result
// does not depend on which came first.
struct ObstacleRaster {
  FloatLayer& occupancy;
  FloatLayer& height;
  FloatLayer& depth;

  std::size_t occupy(int ix, int iy, double top) {
    float& occ = occupancy(ix, iy);
    const std::size_t added = occ == 0.0f ? 1 : 0;
    occ = 1.0f;
    height(ix, iy) = std::max(height(ix, iy), float(top));
    return added;
  }

  std::size_t stamp(const SyntheticObstacle& o, const GridGeometry& g) {
    std::size_t added = 0;
    switch (o.kind) {
      case ObstacleKind::fence:
        forEachCellOnSegment(g, o.end_a, o.end_b, o.radius_m,
                             [&](int ix, int iy) { added += occupy(ix, iy, o.height_m); });
        break;
      case ObstacleKind::boulder: {
        const double r2 = o.radius_m * o.radius_m;
        forEachCellInDisc(g, o.center, o.radius_m, [&](int ix, int iy, double d2) {
          added += occupy(ix, iy, o.height_m * std::sqrt(std::max(0.0, 1.0 - d2 / r2)));
        });
        break;
      }
      case ObstacleKind::depression:
        forEachCellInDisc(g, o.center, o.radius_m, [&](int ix, int iy, double d2) {
          added += occupy(ix, iy, 0.0);
          depth(ix, iy) = std::max(depth(ix, iy), float(pitDepth(o, d2)));
        });
        break;
      default:  // post (a disc never reaches the mix)
        forEachCellInDisc(g, o.center, o.radius_m,
                          [&](int ix, int iy, double) { added += occupy(ix, iy, o.height_m); });
    }
    return added;
  }
};

// Each kind has its own random stream and fills its share of the obstacle cells with cells no
// earlier obstacle took. Pits go first, so that what stands in one stands on its bottom.
void placeMix(const SyntheticTerrainParams& p, const GridGeometry& g, ObstacleRaster& raster,
              std::vector<SyntheticObstacle>& obstacles) {
  static constexpr ObstacleKind kOrder[] = {ObstacleKind::depression, ObstacleKind::fence,
                                            ObstacleKind::boulder, ObstacleKind::post};
  const double target = p.obstacle_density * double(g.cellCount());
  for (ObstacleKind kind : kOrder) {
    const auto share = p.obstacle_mix[std::size_t(kind) - 1];
    const auto kind_target = std::size_t(std::llround(share * target));
    std::mt19937_64 rng(streamSeed(p.seed, 2 + std::uint64_t(kind)));
    const std::size_t max_obstacles = 1000 + 100 * kind_target;
    std::size_t occupied = 0;
    for (std::size_t n = 0; occupied < kind_target && n < max_obstacles; ++n) {
      SyntheticObstacle o = drawObstacle(kind, p, g, rng);
      o.cells = raster.stamp(o, g);
      occupied += o.cells;
      obstacles.push_back(o);
    }
  }
}

void placeObstacles(const SyntheticTerrainParams& p, TerrainMap& map,
                    std::vector<SyntheticObstacle>& obstacles) {
  obstacles.clear();
  FloatLayer& occ = map.addFloatLayer(layers::kOccupancy, 0.0f);
  if (p.obstacle_mix.empty()) return placeDiscs(p, map.geometry(), occ, obstacles);
  FloatLayer depth(occ.nx(), occ.ny(), 0.0f);
  ObstacleRaster raster{occ, map.addFloatLayer(layers::kObstacleHeight, 0.0f), depth};
  placeMix(p, map.geometry(), raster, obstacles);
  std::vector<float>& h = map.floatLayer(layers::kElevation).data();
  for (std::size_t c = 0; c < h.size(); ++c) h[c] -= depth.data()[c];
}

void checkSizeRange(const SizeRange& r, const std::string& name) {
  check(std::isfinite(r.min) && std::isfinite(r.max) && r.min > 0 && r.min <= r.max,
        name + " must satisfy 0 < min <= max (m), got [" + std::to_string(r.min) + ", " +
            std::to_string(r.max) + "]");
}

void validateObstacleMix(const SyntheticTerrainParams& p) {
  check(p.obstacle_mix.empty() || p.obstacle_mix.size() == 4,
        "obstacle_mix must be empty or give 4 shares [post, boulder, fence, depression], got " +
            std::to_string(p.obstacle_mix.size()));
  if (p.obstacle_mix.empty()) return;
  double sum = 0.0;
  for (double f : p.obstacle_mix) {
    check(f >= 0 && f <= 1, "obstacle_mix shares must each be in [0, 1]");
    sum += f;
  }
  check(std::abs(sum - 1.0) <= 1e-6,
        "obstacle_mix must sum to 1 (+-1e-6), got " + std::to_string(sum));
  checkSizeRange(p.post_radius_m, "post_radius_m");
  checkSizeRange(p.post_height_m, "post_height_m");
  checkSizeRange(p.boulder_radius_m, "boulder_radius_m");
  checkSizeRange(p.boulder_height_m, "boulder_height_m");
  checkSizeRange(p.fence_length_m, "fence_length_m");
  checkSizeRange(p.depression_radius_m, "depression_radius_m");
  checkSizeRange(p.depression_depth_m, "depression_depth_m");
  check(std::isfinite(p.fence_thickness_m) && p.fence_thickness_m > 0,
        "fence_thickness_m must be > 0 m");
  check(std::isfinite(p.fence_height_m) && p.fence_height_m > 0, "fence_height_m must be > 0 m");
}

}  // namespace

void validateSyntheticTerrainParams(const SyntheticTerrainParams& p) {
  check(p.cells_x >= 1 && p.cells_y >= 1, "cells_x and cells_y must be >= 1");
  check(std::int64_t(p.cells_x) * std::int64_t(p.cells_y) <= kMaxMapCells,
        "cells_x * cells_y = " + std::to_string(std::int64_t(p.cells_x) * p.cells_y) +
            " cells is beyond the limit; allowed [1, " + std::to_string(kMaxMapCells) +
            "] cells (8192 x 8192, about 40 bytes a cell in a planning map)");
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
  validateObstacleMix(p);
}

const char* toString(ObstacleKind kind) {
  switch (kind) {
    case ObstacleKind::disc:
      return "disc";
    case ObstacleKind::post:
      return "post";
    case ObstacleKind::boulder:
      return "boulder";
    case ObstacleKind::fence:
      return "fence";
    case ObstacleKind::depression:
      return "depression";
  }
  return "?";
}

TerrainMap generateSyntheticTerrain(const SyntheticTerrainParams& p) {
  std::vector<SyntheticObstacle> obstacles;
  return generateSyntheticTerrain(p, obstacles);
}

TerrainMap generateSyntheticTerrain(const SyntheticTerrainParams& p,
                                    std::vector<SyntheticObstacle>& obstacles) {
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

  placeObstacles(p, map, obstacles);
  return map;
}

}  // namespace tp
