#include "prior_map.hpp"

#include <cmath>
#include <numeric>
#include <random>

#include "grid_components.hpp"
#include "sim_random.hpp"
#include "tp/diagnostics.hpp"
#include "tp/params/exact_integer.hpp"

namespace tp::sim {

namespace {

// The block side in cells; the survey resolution must be a whole number of cells.
int blockCells(double resolution_m, const GridGeometry& g) {
  const double ratio = resolution_m / g.resolution();
  const double k = std::round(ratio);
  if (!(k >= 1.0) || std::abs(ratio - k) > 1e-6 * ratio || k > double(std::max(g.nx(), g.ny())))
    throw InputError("prior.resolution_m: " + std::to_string(resolution_m) +
                     " m must be a whole multiple of the map's cell size " +
                     std::to_string(g.resolution()) + " m, at most the map's longer side");
  return int(k);
}

// Blocks along one axis of n cells: block b covers [b k, min(n, (b + 1) k)).
struct BlockAxis {
  int n = 0;
  int k = 1;
  int blocks() const { return (n + k - 1) / k; }
  int begin(int b) const { return b * k; }
  int end(int b) const { return std::min(n, (b + 1) * k); }
  double centre(int b) const { return 0.5 * (begin(b) + end(b) - 1); }  // in cell indices
};

// For each cell of the axis: the block centre at or below it and the weight of the next one
// (0 beyond the outermost centres, which holds the edge value).
struct AxisWeights {
  std::vector<int> lo;
  std::vector<double> w;
};

AxisWeights interpolationWeights(const BlockAxis& a) {
  AxisWeights out;
  const int last = a.blocks() - 1;
  for (int i = 0; i < a.n; ++i) {
    int b = 0;
    double w = 0.0;
    if (i >= a.centre(last)) {
      b = last;
    } else if (i > a.centre(0)) {
      b = std::clamp(int(std::floor((i - a.centre(0)) / a.k)), 0, last - 1);
      w = (i - a.centre(b)) / (a.centre(b + 1) - a.centre(b));
    }
    out.lo.push_back(b);
    out.w.push_back(w);
  }
  return out;
}

std::vector<double> blockMeans(const FloatLayer& z, const BlockAxis& ax, const BlockAxis& ay) {
  std::vector<double> mean(std::size_t(ax.blocks()) * std::size_t(ay.blocks()), 0.0);
  for (int by = 0; by < ay.blocks(); ++by)
    for (int bx = 0; bx < ax.blocks(); ++bx) {
      double sum = 0.0;
      for (int iy = ay.begin(by); iy < ay.end(by); ++iy)
        for (int ix = ax.begin(bx); ix < ax.end(bx); ++ix) sum += z(ix, iy);
      const double cells = double(ax.end(bx) - ax.begin(bx)) * double(ay.end(by) - ay.begin(by));
      mean[std::size_t(by) * std::size_t(ax.blocks()) + std::size_t(bx)] = sum / cells;
    }
  return mean;
}

void priorElevation(const FloatLayer& truth, const BlockAxis& ax, const BlockAxis& ay,
                    FloatLayer& out) {
  const std::vector<double> mean = blockMeans(truth, ax, ay);
  const AxisWeights wx = interpolationWeights(ax), wy = interpolationWeights(ay);
  const int nbx = ax.blocks(), last_x = nbx - 1, last_y = ay.blocks() - 1;
  auto at = [&](int bx, int by) { return mean[std::size_t(by) * std::size_t(nbx) + bx]; };
  for (int iy = 0; iy < ay.n; ++iy) {
    const int y0 = wy.lo[iy], y1 = std::min(y0 + 1, last_y);
    const double v = wy.w[iy];
    for (int ix = 0; ix < ax.n; ++ix) {
      const int x0 = wx.lo[ix], x1 = std::min(x0 + 1, last_x);
      const double u = wx.w[ix];
      const double south = (1.0 - u) * at(x0, y0) + u * at(x1, y0);
      const double north = (1.0 - u) * at(x0, y1) + u * at(x1, y1);
      out(ix, iy) = float((1.0 - v) * south + v * north);
    }
  }
}

void priorSoil(const LabelLayer& truth, const BlockAxis& ax, const BlockAxis& ay, LabelLayer& out) {
  out.legend = truth.legend;
  std::vector<std::size_t> count(truth.legend.size());
  for (int by = 0; by < ay.blocks(); ++by)
    for (int bx = 0; bx < ax.blocks(); ++bx) {
      std::fill(count.begin(), count.end(), 0);
      for (int iy = ay.begin(by); iy < ay.end(by); ++iy)
        for (int ix = ax.begin(bx); ix < ax.end(bx); ++ix) ++count[std::size_t(truth(ix, iy))];
      // max_element returns the first maximum: ties go to the lowest label value.
      const auto majority =
          std::int32_t(std::max_element(count.begin(), count.end()) - count.begin());
      for (int iy = ay.begin(by); iy < ay.end(by); ++iy)
        for (int ix = ax.begin(bx); ix < ax.end(bx); ++ix) out(ix, iy) = majority;
    }
}

// round(fraction * N) of the N obstacles by a partial Fisher-Yates shuffle.
std::vector<bool> chooseObstacles(std::int32_t n, double fraction, std::uint64_t seed) {
  std::vector<std::int32_t> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  const auto keep = std::size_t(std::llround(fraction * double(n)));
  std::mt19937_64 rng(streamSeed(seed, kPriorObstacleStream));
  std::vector<bool> chosen(std::size_t(n), false);
  for (std::size_t i = 0; i < keep; ++i) {
    const auto j = i + std::size_t(unitDraw(rng) * double(order.size() - i));
    std::swap(order[i], order[j]);
    chosen[std::size_t(order[i])] = true;
  }
  return chosen;
}

void priorOccupancy(const FloatLayer& truth, double fraction, std::uint64_t seed, FloatLayer& out) {
  const GridComponents obstacles = obstacleComponents(truth);
  const std::vector<bool> chosen = chooseObstacles(obstacles.count, fraction, seed);
  for (std::size_t c = 0; c < obstacles.id.size(); ++c)
    out.data()[c] = obstacles.id[c] >= 0 && chosen[std::size_t(obstacles.id[c])] ? 1.0f : 0.0f;
}

}  // namespace

const ParamSchema& PriorParams::schema() {
  const PriorParams d;
  static const ParamSchema s{
      numberParam("resolution_m", d.resolution_m, "m", 1e-3, 1e4,
                  "survey resolution: the DEM and the soil labels are averaged over blocks of "
                  "this size (a whole number of cells)"),
      numberParam("obstacle_fraction", d.obstacle_fraction, "1", 0.0, 1.0,
                  "share of the true obstacles (whole ones, chosen at random) the prior shows"),
      integerParam("seed", d.seed, -1, kMaxExactInteger, "random seed; -1 uses the run's seed"),
  };
  return s;
}

PriorParams PriorParams::fromParams(const ParamValues& v) {
  PriorParams p;
  p.resolution_m = v.number("resolution_m");
  p.obstacle_fraction = v.number("obstacle_fraction");
  p.seed = v.integer("seed");
  return p;
}

std::uint64_t PriorParams::seedFor(std::uint64_t run_seed) const {
  return seed == -1 ? run_seed : std::uint64_t(seed);
}

TerrainMap makePriorMap(const SimWorld& world, const PriorParams& params, std::uint64_t run_seed) {
  if (!(params.obstacle_fraction >= 0.0 && params.obstacle_fraction <= 1.0))
    throw InputError("prior.obstacle_fraction: " + std::to_string(params.obstacle_fraction) +
                     " must be in [0, 1]");
  const TerrainMap& truth = world.map();
  const GridGeometry& g = truth.geometry();
  const int k = blockCells(params.resolution_m, g);
  const BlockAxis ax{g.nx(), k}, ay{g.ny(), k};

  TerrainMap prior(g);
  prior.setCrsWkt(truth.crsWkt());
  priorElevation(truth.floatLayer(tp::layers::kElevation), ax, ay,
                 prior.addFloatLayer(tp::layers::kElevation));
  priorSoil(truth.labelLayer(tp::layers::kSoilLabel), ax, ay,
            prior.addLabelLayer(tp::layers::kSoilLabel));
  priorOccupancy(truth.floatLayer(tp::layers::kOccupancy), params.obstacle_fraction,
                 params.seedFor(run_seed), prior.addFloatLayer(tp::layers::kOccupancy));
  return prior;
}

}  // namespace tp::sim
