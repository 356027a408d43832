#include "trial_list.hpp"

#include <cmath>
#include <random>

#include "prior_map.hpp"
#include "sim_random.hpp"
#include "sim_settings.hpp"
#include "sim_world.hpp"
#include "tp/io/map_source.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"

namespace tp::bench {

namespace {

// Streams of a map's seed, apart from the generator's (0-6) and the simulator's (101-103).
constexpr std::uint64_t kDensityStream = 201;
constexpr std::uint64_t kPairStream = 202;
constexpr std::uint64_t kRunStreamBase = 1000;

double uniform(std::mt19937_64& rng, double lo, double hi) { return uniformDraw(rng, lo, hi); }

}  // namespace

std::vector<MapDraw> drawMaps(const MapsSpec& maps) {
  std::vector<MapDraw> out;
  for (int i = 0; i < maps.count; ++i) {
    MapDraw m;
    m.index = i;
    m.seed = maps.seed + std::uint64_t(i);
    std::mt19937_64 rng(streamSeed(m.seed, kDensityStream));
    m.obstacle_density = uniform(rng, maps.density_min, maps.density_max);
    out.push_back(m);
  }
  return out;
}

std::vector<PosePair> drawPairs(const PairsSpec& p, const MapDraw& map, double width_m,
                                double height_m, const PoseTest& admissible) {
  std::mt19937_64 rng(streamSeed(map.seed, kPairStream));
  const double lo_x = p.margin_m, hi_x = width_m - p.margin_m;
  const double lo_y = p.margin_m, hi_y = height_m - p.margin_m;
  auto inside = [&](double x, double y) {
    return x >= lo_x && x <= hi_x && y >= lo_y && y <= hi_y;
  };
  std::vector<PosePair> out;
  for (int attempt = 0; attempt < p.max_attempts && int(out.size()) < p.per_map; ++attempt) {
    // Every attempt takes the same four draws, so a rejection never shifts the stream.
    const double x = uniform(rng, lo_x, hi_x), y = uniform(rng, lo_y, hi_y);
    const double d = uniform(rng, p.min_distance_m, p.max_distance_m);
    const double bearing = uniform(rng, 0.0, 2.0 * M_PI);
    const double gx = x + d * std::cos(bearing), gy = y + d * std::sin(bearing);
    if (!(lo_x <= hi_x && lo_y <= hi_y) || !inside(gx, gy)) continue;
    const double yaw = std::atan2(gy - y, gx - x);
    const PosePair pair{{x, y, yaw}, {gx, gy, yaw}};
    if (admissible(pair.start) && admissible(pair.goal)) out.push_back(pair);
  }
  if (int(out.size()) < p.per_map)
    throw InputError(
        "map " + std::to_string(map.index) + " (seed " + std::to_string(map.seed) +
        "): placed only " + std::to_string(out.size()) + " of " + std::to_string(p.per_map) +
        " start-goal pairs " + std::to_string(p.min_distance_m) + "-" +
        std::to_string(p.max_distance_m) + " m apart in " + std::to_string(p.max_attempts) +
        " draws (pairs.max_attempts); the map is " + std::to_string(width_m) + " x " +
        std::to_string(height_m) + " m with a " + std::to_string(p.margin_m) + " m margin");
  return out;
}

PipelineConfig trialConfig(const PipelineConfig& row, const MapsSpec& maps, const MapDraw& map) {
  PipelineConfig c = row;
  c.seed = map.seed;
  c.map.params.set("cells_x", std::int64_t(maps.cells_x), maps.where);
  c.map.params.set("cells_y", std::int64_t(maps.cells_y), maps.where);
  c.map.params.set("resolution_m", maps.resolution_m, maps.where);
  c.map.params.set("seed", std::int64_t(map.seed), maps.where);
  c.map.params.set("obstacle_density", map.obstacle_density, maps.where);
  return c;
}

std::vector<PosePair> drawAdmissiblePairs(const BenchConfig& bench, const MapDraw& map,
                                          const PluginRegistry& registry) {
  PipelineConfig c = trialConfig(bench.base, bench.maps, map);
  c.primitives.reset();
  c.global_planner.reset();
  c.local_repairer.reset();
  // The truth and the prior exactly as Simulation builds them for this map's trials.
  TerrainMap truth_map = buildMap(c.map, c.seed);
  const AssembledPipeline truth = assemblePipeline(c, registry, TerrainMap(truth_map));
  const sim::SimSettings s = sim::SimSettings::fromConfig(c);
  const sim::SimWorld world = sim::SimWorld::create(std::move(truth_map), s.world, c.seed);
  const AssembledPipeline prior =
      assemblePipeline(c, registry, sim::makePriorMap(world, s.prior, c.seed));
  const double w = bench.maps.cells_x * bench.maps.resolution_m;
  const double h = bench.maps.cells_y * bench.maps.resolution_m;
  return drawPairs(bench.pairs, map, w, h, [&](const Pose2& p) {
    return truth.evaluator->checkPose(p).admissible && prior.evaluator->checkPose(p).admissible;
  });
}

std::uint64_t runSeed(const MapDraw& map, int pair) {
  return streamSeed(map.seed, kRunStreamBase + std::uint64_t(pair));
}

std::string TrialSpec::key(const BenchConfig& b) const {
  return std::to_string(map.index) + ":" + std::to_string(pair) + ":" + b.rows[row].name;
}

std::string TrialSpec::id(const BenchConfig& b) const {
  return std::to_string(map.index) + "-" + std::to_string(pair) + "-" + b.rows[row].name;
}

std::vector<TrialSpec> trialList(const BenchConfig& bench, const std::vector<MapDraw>& maps,
                                 const std::vector<std::vector<PosePair>>& pairs) {
  std::vector<TrialSpec> out;
  for (const MapDraw& m : maps)
    for (int p = 0; p < bench.pairs.per_map; ++p)
      for (std::size_t r = 0; r < bench.rows.size(); ++r)
        out.push_back({out.size(), m, p, r, runSeed(m, p),
                       pairs.at(std::size_t(m.index)).at(std::size_t(p))});
  return out;
}

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  try {
    std::size_t a = 0, b = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    s.index = std::stoi(text.substr(0, slash), &a);
    s.count = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InputError("--shard '" + text + "': expected I/N with integers, e.g. 0/2");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw InputError("--shard " + text + ": need N >= 1 and 0 <= I < N (shards are 0/N ... " +
                     "N-1/N)");
  return s;
}

std::vector<TrialSpec> shardOf(const std::vector<TrialSpec>& trials, const Shard& shard) {
  std::vector<TrialSpec> out;
  for (const TrialSpec& t : trials)
    if (shard.contains(t.index)) out.push_back(t);
  return out;
}

TrialKey parseTrialKey(const std::string& text, const BenchConfig& b) {
  const auto c1 = text.find(':');
  const auto c2 = c1 == std::string::npos ? c1 : text.find(':', c1 + 1);
  TrialKey k;
  try {
    if (c2 == std::string::npos) throw std::invalid_argument("colons");
    std::size_t a = 0, p = 0;
    k.map = std::stoi(text.substr(0, c1), &a);
    k.pair = std::stoi(text.substr(c1 + 1, c2 - c1 - 1), &p);
    if (a != c1 || p != c2 - c1 - 1) throw std::invalid_argument("trailing");
    k.row = text.substr(c2 + 1);
  } catch (const std::exception&) {
    throw InputError("--trial '" + text + "': expected MAP:PAIR:PLANNER, e.g. 0:3:hybrid");
  }
  if (k.map < 0 || k.map >= b.maps.count)
    throw InputError("--trial " + text + ": map " + std::to_string(k.map) + " is not in 0.." +
                     std::to_string(b.maps.count - 1));
  if (k.pair < 0 || k.pair >= b.pairs.per_map)
    throw InputError("--trial " + text + ": pair " + std::to_string(k.pair) + " is not in 0.." +
                     std::to_string(b.pairs.per_map - 1));
  if (!b.findRow(k.row)) {
    std::string names;
    for (const RowSpec& r : b.rows) names += (names.empty() ? "" : ", ") + r.name;
    throw InputError("--trial " + text + ": no planner '" + k.row + "' (planners: " + names + ")");
  }
  return k;
}

std::size_t trialIndex(const BenchConfig& b, const TrialKey& k) {
  const auto row = std::size_t(b.findRow(k.row) - b.rows.data());
  return (std::size_t(k.map) * std::size_t(b.pairs.per_map) + std::size_t(k.pair)) * b.rows.size() +
         row;
}

}  // namespace tp::bench
