#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "bench_config.hpp"
#include "tp/geometry/pose.hpp"

namespace tp::bench {

// One generated world of the protocol.
struct MapDraw {
  int index = 0;
  std::uint64_t seed = 0;  // the map source's seed and the config's (world, prior)
  double obstacle_density = 0;
};

// Map i: seed maps.seed + i, obstacle density uniform in [min, max] from a stream of that seed.
std::vector<MapDraw> drawMaps(const MapsSpec& maps);

struct PosePair {
  Pose2 start, goal;
};

// The pairs of one map by rejection sampling from a stream of the map's seed: the start
// uniform inside the margin, the goal at a distance uniform in [min, max] and a bearing uniform
// in [0, 2 pi), both inside the margin and admitted by `admissible`; both poses face from the
// start to the goal. Throws InputError when max_attempts draws do not place per_map pairs.
using PoseTest = std::function<bool(const Pose2&)>;
std::vector<PosePair> drawPairs(const PairsSpec& pairs, const MapDraw& map, double width_m,
                                double height_m, const PoseTest& admissible);

// The row's config for a trial on `map`: the bench's map fields and seeds written in.
PipelineConfig trialConfig(const PipelineConfig& row, const MapsSpec& maps, const MapDraw& map);

// drawPairs on `map` as the base config's cost model sees it: a pose is admitted when the edge
// evaluator admits it on the TRUE world (the footprint clear of obstacles and lethal cells, the
// attitude within limits) and on the PRIOR the planner starts from (a coarse survey can make a
// drivable pose look lethal; a trial from there measures the prior, not the planner).
std::vector<PosePair> drawAdmissiblePairs(const BenchConfig& bench, const MapDraw& map,
                                          const PluginRegistry& registry);

// One closed-loop run of the protocol. Global order: map-major, then pair, then row; trial k
// belongs to shard k mod N.
struct TrialSpec {
  std::size_t index = 0;
  MapDraw map;
  int pair = 0;
  std::size_t row = 0;
  std::uint64_t run_seed = 0;  // the sensors' stream: the same for every row of a pair
  PosePair poses;

  std::string key(const BenchConfig& b) const;  // "MAP:PAIR:PLANNER", for --trial
  std::string id(const BenchConfig& b) const;   // "MAP-PAIR-PLANNER", for runs/
};

// The sensors' seed of pair `pair` on a map.
std::uint64_t runSeed(const MapDraw& map, int pair);

// Every trial, in global order; `pairs[m]` are map m's pairs.
std::vector<TrialSpec> trialList(const BenchConfig& bench, const std::vector<MapDraw>& maps,
                                 const std::vector<std::vector<PosePair>>& pairs);

// "I/N" of --shard.
struct Shard {
  int index = 0, count = 1;
  bool contains(std::size_t trial) const {
    return trial % std::size_t(count) == std::size_t(index);
  }
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};
Shard parseShard(const std::string& text);  // InputError unless 0 <= I < N
std::vector<TrialSpec> shardOf(const std::vector<TrialSpec>& trials, const Shard& shard);

// "MAP:PAIR:PLANNER" of --trial, checked against the config (InputError naming what exists).
struct TrialKey {
  int map = 0, pair = 0;
  std::string row;
};
TrialKey parseTrialKey(const std::string& text, const BenchConfig& bench);
std::size_t trialIndex(const BenchConfig& bench, const TrialKey& key);

}  // namespace tp::bench
