// tplan bench-repair: the repair benchmark of issue 6 on a config's map and vehicle. Each trial
// puts the vehicle somewhere along the seeded backbone, drops a 1 m obstacle on the path 10 m
// ahead, lets the hybrid pipeline repair, and checks the repair against a from-scratch oracle.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "sample_stats.hpp"
#include "tp/config/pipeline_config.hpp"
#include "tp/motion/path_on_lattice.hpp"
#include "tp/motion/path_primitive.hpp"
#include "tp/pipeline/hybrid_pipeline.hpp"
#include "tp/pipeline/plugin_factory.hpp"
#include "tp/search/repair_oracle.hpp"

namespace tp::cli {

namespace {

using json = nlohmann::ordered_json;

struct BenchRepairOptions {
  std::string config;
  int trials = 20;
  double ahead_m = 10.0, obstacle_m = 1.0;
  bool json = false;
};

struct Trial {
  std::string action;
  double repair_ms = NAN, tick_ms = NAN, expansions = NAN, scratch_expansions = NAN;
  bool oracle_equal = false;
};

std::size_t sampleAt(const Path& path, double s) {
  std::size_t i = 0;
  while (i + 1 < path.size() && path[i].s < s) ++i;
  return i;
}

// Writes `value` into the occupancy cells within `radius` of `centre`; returns the change and
// what was there before.
MapChange setObstacle(TerrainMap& map, const Pose2& centre, double radius,
                      std::vector<float>* previous, const std::vector<float>* restore) {
  FloatLayer& occ = map.floatLayer(layers::kOccupancy);
  const GridGeometry& g = map.geometry();
  const int r = int(std::ceil(radius * g.inverseResolution())) + 1;
  const auto c = g.cellAt(centre.position());
  if (!c) throw InputError("the obstacle centre is off the map");
  const CellRegion region = g.clip({c->ix - r, c->iy - r, c->ix + r + 1, c->iy + r + 1});
  std::size_t k = 0;
  for (int iy = region.iy0; iy < region.iy1; ++iy)
    for (int ix = region.ix0; ix < region.ix1; ++ix) {
      const Eigen::Vector2d p = g.cellCenter({ix, iy});
      if (previous) previous->push_back(occ(ix, iy));
      if (restore)
        occ(ix, iy) = (*restore)[k++];
      else if ((p - centre.position()).norm() <= radius)
        occ(ix, iy) = 1.0f;
    }
  return {layers::kOccupancy, region};
}

Trial runTrial(const PipelineConfig& config, AssembledPipeline& p, HybridPipeline& h,
               LocalRepairer& scratch, const Path& backbone, const Pose2& goal, double s_vehicle,
               const BenchRepairOptions& o) {
  Trial t;
  const HybridParams params = HybridParams::from(config.hybrid);
  const Pose2 vehicle = backbone[sampleAt(backbone, s_vehicle)].pose;
  const std::size_t vi = sampleAt(backbone, s_vehicle);
  h.startWith(backbone, goal, vehicle);
  std::vector<float> before;
  const Pose2 post = backbone[sampleAt(backbone, s_vehicle + o.ahead_m)].pose;
  const MapChange change = setObstacle(*p.map, post, 0.5 * o.obstacle_m, &before, nullptr);
  // A repair sliced over ticks (hybrid.repair_slice_*) goes on while the vehicle stands.
  TickResult r = h.tick(0.0, vehicle, {change});
  double repair_ms = r.timing_ms.at("planner_update"), tick_ms = 0.0, expansions = 0.0;
  for (int k = 1;; ++k) {
    repair_ms += r.timing_ms.count("repair") ? r.timing_ms.at("repair") : 0.0;
    tick_ms = std::max(tick_ms, r.timing_ms.at("total"));
    expansions += r.stats.count("expansions") ? r.stats.at("expansions") : 0.0;
    if (r.action != HybridAction::repairing || k > 100000) break;
    r = h.tick(0.01 * k, vehicle, {});
  }
  t.action = toString(r.action);
  if (!r.repair_failure.empty()) std::cerr << "trial: not repaired: " << r.repair_failure << "\n";
  if (r.action == HybridAction::repaired) {
    // The repairer's whole share of the change: re-pricing the edges it crosses (its
    // onMapUpdate) and the search, over all the ticks it took; the longest of those ticks.
    t.repair_ms = repair_ms;
    t.tick_ms = tick_ms;
    t.expansions = expansions;
    // The repaired cost from the splice state on, against the oracle's from scratch (the
    // repaired path itself is a bound that keeps the oracle's graph small).
    const StateLattice& lattice = p.primitives->lattice();
    const std::size_t k = firstLatticeSample(lattice, backbone, vi, params.splice_ahead_m);
    const Path& now = h.committed();
    std::size_t j = 0;
    while (j < now.size() && !posesMeet(now[j].pose, backbone[k].pose)) ++j;
    if (j + 1 < now.size()) {
      const double repaired = p.evaluator->evaluate(primitiveAlong(now, j, now.size() - 1)).cost;
      const double horizon = config.local_repairer->params.has("horizon_m")
                                 ? config.local_repairer->params.number("horizon_m")
                                 : INFINITY;
      const auto oracle =
          search::repairOracle(lattice, *p.evaluator, backbone, k, horizon, repaired);
      // The repairer's own sum over its lattice edges is the number to compare: J of the
      // spliced path re-integrated as one primitive partitions the pose-term quadrature
      // differently (about 1e-4 relative apart), which says nothing about optimality.
      const double claimed = r.stats.count("total_cost") ? r.stats.at("total_cost") : repaired;
      t.oracle_equal = oracle.found() && std::abs(claimed - oracle.cost) <= 1e-9 * claimed;
    }
    scratch.setBackbone(backbone, goal);
    const RepairResult s = scratch.repair({backbone[k].pose, PlanBudget(10.0)});
    if (s.stats.count("expansions")) t.scratch_expansions = s.stats.at("expansions");
  }
  h.tick(0.0, vehicle, {setObstacle(*p.map, post, 0.5 * o.obstacle_m, nullptr, &before)});
  return t;
}

json statsJson(const hosts::SampleStats& s) {
  return {{"p50", s.p50}, {"p99", s.p99}, {"max", s.max}, {"mean", s.mean}};
}

json repairSummary(const std::vector<Trial>& trials) {
  std::vector<double> repair, tick;
  double inc = 0, scratch = 0;
  int equal = 0, repaired = 0;
  json actions = json::object();
  for (const Trial& t : trials) {
    actions[t.action] = actions.value(t.action, 0) + 1;
    if (t.action != "repaired") continue;
    ++repaired;
    repair.push_back(t.repair_ms);
    tick.push_back(t.tick_ms);
    if (std::isfinite(t.expansions) && std::isfinite(t.scratch_expansions))
      inc += t.expansions, scratch += t.scratch_expansions;
    equal += t.oracle_equal;
  }
  const double n = double(trials.size());
  return {{"trials", trials.size()},
          {"actions", actions},
          {"repaired_fraction", repaired / n},
          {"repair_ms", statsJson(hosts::sampleStats(repair))},
          {"tick_ms", statsJson(hosts::sampleStats(tick))},
          {"expansions_ratio", inc > 0 ? json(scratch / inc) : json(nullptr)},
          {"oracle_equal_fraction", repaired ? json(equal / double(repaired)) : json(nullptr)}};
}

void printRepairSummary(const json& j) {
  std::cout << std::setprecision(4) << j["trials"] << " trials, repaired "
            << 100.0 * j["repaired_fraction"].get<double>() << " % (" << j["actions"].dump()
            << ")\n"
            << "repair ms: p50 " << j["repair_ms"]["p50"] << ", p99 " << j["repair_ms"]["p99"]
            << ", max " << j["repair_ms"]["max"] << "\n"
            << "tick ms:   p50 " << j["tick_ms"]["p50"] << ", p99 " << j["tick_ms"]["p99"]
            << ", max " << j["tick_ms"]["max"] << "\n"
            << "expansions from scratch / incremental: " << j["expansions_ratio"] << "\n"
            << "repairs equal to the oracle: " << j["oracle_equal_fraction"] << "\n";
}

}  // namespace

Action addBenchRepairCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench-repair", "Repair benchmark: an obstacle appears on the committed path, N times");
  auto o = std::make_shared<BenchRepairOptions>();
  cmd->add_option("CONFIG", o->config,
                  "Pipeline config with global_planner, local_repairer, start and goal")
      ->required();
  cmd->add_option("--trials", o->trials, "Number of trials")->check(CLI::Range(1, 100000));
  cmd->add_option("--ahead", o->ahead_m, "Obstacle distance ahead of the vehicle (m)")
      ->check(CLI::Range(1.0, 1000.0));
  cmd->add_option("--size", o->obstacle_m, "Obstacle diameter (m)")->check(CLI::Range(0.05, 20.0));
  cmd->add_flag("--json", o->json,
                "Print JSON: trials, repair_ms {p50, p99, max}, expansions_ratio, "
                "oracle_equal_fraction");
  return [o] {
    PluginRegistry registry;
    registry.addDefaultDirectories();
    const PipelineConfig config = loadConfig(o->config, registry);
    if (!config.global_planner || !config.local_repairer || !config.start || !config.goal)
      throw InputError(o->config +
                       ": bench-repair needs global_planner:, local_repairer:, start: and goal:");
    AssembledPipeline p = assemblePipeline(config, registry);
    HybridPipeline h(p, HybridParams::from(config.hybrid));
    const TickResult seeded = h.start(*config.start, *config.goal);
    if (seeded.action != HybridAction::seeded) {
      std::cerr << "the global planner found no backbone: " << seeded.status.message << "\n";
      return int(kJobFailed);
    }
    const Path backbone = h.committed();
    const double usable = backbone.back().s - o->ahead_m - 5.0;
    if (usable <= 0)
      throw InputError("the backbone is " + std::to_string(backbone.back().s) +
                       " m long: too short for an obstacle " + std::to_string(o->ahead_m) +
                       " m ahead");
    auto scratch = makeConfiguredPlugin<LocalRepairer>(
        registry, *config.local_repairer, plannerContext(config, p, *config.local_repairer));
    std::vector<Trial> trials;
    for (int i = 0; i < o->trials; ++i)
      trials.push_back(runTrial(config, p, h, *scratch, backbone, *config.goal,
                                usable * (i + 0.5) / o->trials, *o));
    const json j = repairSummary(trials);
    if (o->json)
      std::cout << j.dump(2) << "\n";
    else
      printRepairSummary(j);
    return int(kOk);
  };
}

}  // namespace tp::cli
