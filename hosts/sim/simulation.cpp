#include "simulation.hpp"

#include <cmath>

#include "path_follower.hpp"
#include "prior_map.hpp"
#include "sensor_log.hpp"
#include "sim_random.hpp"
#include "terrain_mapper.hpp"
#include "tp/map/region_set.hpp"
#include "tp/motion/state_lattice.hpp"
#include "tp/pipeline/hybrid_pipeline.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"
#include "tp/plan/stopwatch.hpp"
#include "tp/search/lattice_oracle.hpp"
#include "vehicle_kinematics.hpp"

namespace tp::sim {

Simulation::Simulation(const PipelineConfig& config, const PluginRegistry& registry)
    : Simulation(config, registry, buildMap(config.map, config.seed)) {}

Simulation::Simulation(const PipelineConfig& config, const PluginRegistry& registry,
                       TerrainMap truth)
    : config_(&config), registry_(&registry), settings_(SimSettings::fromConfig(config)) {
  world_ =
      std::make_unique<SimWorld>(SimWorld::create(std::move(truth), settings_.world, config.seed));
  prior_ = makePriorMap(*world_, settings_.prior, config.seed);
  if (settings_.simulation.perception)
    lidar_ = std::make_unique<LidarEmulator>(settings_.lidar, world_->geometry(),
                                             world_->map().floatLayer(layers::kSurface));
}

Simulation::~Simulation() = default;

namespace {

// The sensors' noise and the soil confusion: a stream of its own (sim_random.hpp).
constexpr std::uint64_t kSensorStream = 103;

// The planning share of a tick: everything but the fusion of map changes into costs.
double planningMs(const std::map<std::string, double>& timing) {
  double sum = 0;
  for (const char* k : {"planner_update", "trigger", "repair", "reseed", "seed", "prime"})
    if (auto it = timing.find(k); it != timing.end()) sum += it->second;
  return sum;
}

// A config for pricing motion on the true map: the same cost terms, primitives and vehicle,
// no planners.
PipelineConfig oracleConfig(const PipelineConfig& c) {
  PipelineConfig o = c;
  o.global_planner.reset();
  o.local_repairer.reset();
  return o;
}

}  // namespace

// One trial: the state the loop carries from tick to tick.
class Simulation::Trial {
 public:
  Trial(const Simulation& sim, const Pose2& start, const Pose2& goal, std::uint64_t seed)
      : sim_(sim),
        s_(sim.settings_),
        truth_(assemblePipeline(oracleConfig(*sim.config_), *sim.registry_,
                                TerrainMap(sim.world_->map()))),
        oracle_(runOracle(start, goal)),
        pipeline_(assemblePipeline(*sim.config_, *sim.registry_, TerrainMap(sim.prior_))),
        hybrid_(pipeline_, HybridParams::from(sim.config_->hybrid)),
        judge_(sim.world_->map(), sim.config_->vehicle, s_.judge),
        follower_(s_.follower, sim.config_->vehicle.speed_mps),
        kinematics_(sim.config_->vehicle,
                    {s_.follower.acceleration_mps2, s_.follower.steering_rate_radps}),
        rng_(streamSeed(seed, kSensorStream)) {
    r_.seed = seed;
    r_.start = start;
    r_.goal = goal;
    state_.pose = start;
    if (sim.lidar_)
      mapper_ = std::make_unique<perception::TerrainMapper>(*pipeline_.map, s_.mapping);
  }

  RunResult run(const RunOptions& options) {
    const auto t0 = SteadyClock::now();
    if (!options.record_dir.empty()) startLog(options);
    const ProgressFn& progress = options.progress;
    // The vehicle looks around before it plans; the clock starts when it sets off.
    for (int k = 0; k < s_.simulation.initial_scans; ++k) sense(0.0);
    if (!pending_.empty()) {
      for (const MapChange& c : takePending()) pipeline_.map->markDirty(c.layer, c.region);
      applyMapChanges(pipeline_);
    }
    if (!seed()) return finish(t0);
    const double dt = 1.0 / s_.simulation.rate_hz;
    const double horizon = judge_.simTimeLimit(r_.start, r_.goal);
    double next_scan = sim_.lidar_ ? 1.0 / s_.lidar.rate_hz : INFINITY;
    double next_update = 1.0 / s_.simulation.map_update_hz;
    double next_progress =
        s_.simulation.progress_every_s > 0 ? s_.simulation.progress_every_s : INFINITY;
    for (long k = 1;; ++k) {
      const double t = k * dt;
      if (t >= next_scan - 1e-9) {
        sense(t);
        next_scan += 1.0 / s_.lidar.rate_hz;
      }
      const bool deliver = t >= next_update - 1e-9;
      if (deliver) next_update += 1.0 / s_.simulation.map_update_hz;
      if (!tick(t, deliver) || !drive(t, dt)) break;
      if (t > horizon) {
        end(Outcome::timeout, "simulated time beyond " + std::to_string(horizon) + " s");
        break;
      }
      if (r_.planning_cpu_ms > 1e3 * s_.judge.planning_time_limit_s) {
        end(Outcome::timeout, "planning time beyond the limit");
        break;
      }
      if (progress && t >= next_progress) {
        progress(t, (state_.pose.position() - r_.goal.position()).norm(), r_.repairs);
        next_progress += s_.simulation.progress_every_s;
      }
    }
    return finish(t0);
  }

 private:
  // One LiDAR revolution and soil sighting, mapped into the belief; the changes wait for the
  // next delivery to the planner.
  void sense(double t) {
    if (!sim_.lidar_) return;
    const auto t0 = SteadyClock::now();
    const TerrainContact c = judge_.contact(state_.pose);
    const Eigen::Vector3d at(state_.pose.x, state_.pose.y, c.known ? c.z : 0.0);
    const auto scan = sim_.lidar_->scan(
        sim_.lidar_->sensorToWorld(at, state_.pose.yaw, c.pitch, c.roll), t, rng_);
    lidar_ms_ += msSince(t0);
    const auto soil = soilSighting();
    if (log_) log_->addScan(scan), log_->addSoilSighting(t, soil);
    const auto t1 = SteadyClock::now();
    for (const MapChange& ch : mapper_->integrate(scan)) addPending(ch);
    for (const MapChange& ch : mapper_->observeSoil(soil)) addPending(ch);
    mapping_ms_ += msSince(t1);
  }

  // The true labels of the cells near the vehicle, each replaced by another label with the
  // confusion probability.
  std::vector<std::pair<CellIndex, std::int32_t>> soilSighting() {
    std::vector<std::pair<CellIndex, std::int32_t>> seen;
    const double r = s_.simulation.soil_range_m;
    if (r <= 0) return seen;
    const TerrainMap& truth = sim_.world_->map();
    const LabelLayer& labels = truth.labelLayer(layers::kSoilLabel);
    const int classes = int(labels.legend.size());
    const GridGeometry& g = truth.geometry();
    const Eigen::Vector2d p = state_.pose.position();
    const CellRegion box = g.regionOf(p - Eigen::Vector2d(r, r), p + Eigen::Vector2d(r, r));
    for (int iy = box.iy0; iy < box.iy1; ++iy)
      for (int ix = box.ix0; ix < box.ix1; ++ix) {
        if ((g.cellCenter({ix, iy}) - p).squaredNorm() > r * r) continue;
        std::int32_t label = labels(ix, iy);
        if (classes > 1 && unitDraw(rng_) < s_.simulation.soil_confusion)
          label = (label + 1 + std::int32_t(unitDraw(rng_) * (classes - 1))) % classes;
        seen.push_back({{ix, iy}, label});
      }
    return seen;
  }

  void addPending(const MapChange& c) { pending_[c.layer].add(c.region); }

  std::vector<MapChange> takePending() {
    std::vector<MapChange> out;
    for (const auto& [layer, regions] : pending_)
      for (const CellRegion& region : regions.regions()) out.push_back({layer, region});
    pending_.clear();
    return out;
  }

  bool seed() {
    const TickResult res = hybrid_.start(r_.start, r_.goal);
    record(0.0, res);
    if (hybrid_.stopped()) {
      end(Outcome::planner_failed, "no initial path: " + res.status.message);
      return false;
    }
    return true;
  }

  // `deliver`: hand the changes mapped since the last delivery to the planner.
  bool tick(double t, bool deliver) {
    const TickResult res = hybrid_.tick(t, state_.pose, deliver ? takePending() : kNoChanges);
    record(t, res);
    if (res.path_changed) follower_.reset(hybrid_.progress());
    if (hybrid_.stopped()) {
      end(Outcome::planner_failed, "the pipeline stopped: " + res.status.message);
      return false;
    }
    return true;
  }

  bool drive(double t, double dt) {
    FollowState f;
    const DriveCommand c = follower_.command(hybrid_.committed(), state_, &f);
    if (f.arrived) {
      end(Outcome::success, "");
      return false;
    }
    const VehicleState next = kinematics_.step(state_, c, dt);
    priceMotion(next);
    state_ = next;
    const TerrainContact contact = judge_.contact(state_.pose);
    r_.trajectory.push_back({t, state_.pose, state_.speed_mps, state_.curvature, contact.z,
                             contact.pitch, contact.roll, f.cross_track_m});
    if (log_)
      log_->addPose(t, state_.pose.x, state_.pose.y, state_.pose.yaw, contact.z, contact.pitch,
                    contact.roll, state_.speed_mps);
    if (auto v = judge_.check(state_.pose)) {
      r_.failure = v;
      end(v->outcome, v->detail);
      return false;
    }
    return true;
  }

  // J of the step just driven, on the true map (the cost the oracle's is compared with).
  void priceMotion(const VehicleState& next) {
    const double u = next.odometer_m - state_.odometer_m;
    if (u <= 0 || !driven_cost_) return;
    Primitive step;
    step.start = state_.pose;
    const char type = next.curvature > 0 ? 'L' : next.curvature < 0 ? 'R' : 'S';
    step.segments.push_back({type, next.curvature, next.speed_mps < 0 ? -u : u});
    const EdgeEvaluation e = truth_.evaluator->evaluate(step);
    if (e.admissible)
      *driven_cost_ += e.cost;
    else
      driven_cost_.reset();
  }

  void record(double t, const TickResult& res) {
    for (const auto& [k, ms] : res.timing_ms) r_.tick_ms[k].push_back(ms);
    r_.tick_ms["lidar"].push_back(lidar_ms_);
    r_.tick_ms["mapping"].push_back(mapping_ms_);
    lidar_ms_ = mapping_ms_ = 0;
    r_.planning_cpu_ms += planningMs(res.timing_ms);
    if (res.action == HybridAction::repaired) ++r_.repairs;
    if (res.action == HybridAction::reseeded) ++r_.reseeds;
    if (!res.repair_failure.empty()) ++r_.repair_failures[res.repair_failure];
    if (auto ms = res.timing_ms.find("repair"); ms != res.timing_ms.end()) {
      repair_ms_ += ms->second;
      if (auto e = res.stats.find("expansions"); e != res.stats.end()) expansions_ += e->second;
    }
    if (res.path_changed || res.action == HybridAction::seeded) {
      PlanSnapshot snap{t, toString(res.action), res.trigger, hybrid_.committed(), {}, {}};
      if (res.action == HybridAction::repaired)
        snap.repair_ms = repair_ms_, snap.expansions = expansions_;
      r_.plans.push_back(std::move(snap));
    }
    // A repair goes on while the tick says `repairing`; anything else ends it.
    if (res.action != HybridAction::repairing) repair_ms_ = expansions_ = 0.0;
  }

  void startLog(const RunOptions& options) {
    log_.emplace(options.record_dir, options.record_meta);
    const TerrainMap& truth = sim_.world_->map();
    log_->setSoilGrid(truth.geometry(), truth.labelLayer(layers::kSoilLabel).legend);
  }

  void end(Outcome o, std::string reason) {
    r_.outcome = o;
    r_.reason = std::move(reason);
  }

  struct Oracle {
    bool run = false, feasible = false;
    std::optional<double> cost;
  };

  // Before the planner's pipeline exists: the search's graph (~160 MB on the default world)
  // is freed before the belief, the mapping and the trees take theirs.
  Oracle runOracle(const Pose2& start, const Pose2& goal) const {
    if (!s_.simulation.oracle || !truth_.primitives) return {};
    const StateLattice& lattice = truth_.primitives->lattice();
    const Eigen::Vector2d a = start.position(), b = goal.position();
    const double budget = s_.simulation.oracle_slack * (b - a).norm() + 10.0;
    const search::LatticeRegion inside = [&](const LatticeState& s) {
      const Eigen::Vector2d p = lattice.pose(s).position();
      return (p - a).norm() + (p - b).norm() <= budget;
    };
    const auto found =
        search::latticeDijkstra(lattice, *truth_.evaluator, lattice.nearestState(start),
                                {{lattice.nearestState(goal), 0.0}}, inside);
    Oracle o{true, found.found(), std::nullopt};
    if (found.found()) o.cost = found.cost;
    return o;
  }

  RunResult finish(SteadyClock::time_point t0) {
    r_.path_length_m = state_.odometer_m;
    r_.path_cost = driven_cost_;
    r_.sim_time_s = r_.trajectory.empty() ? 0.0 : r_.trajectory.back().t;
    r_.wall_time_s = msSince(t0) / 1e3;
    r_.oracle_run = oracle_.run;
    r_.feasible = oracle_.feasible;
    r_.oracle_cost = oracle_.cost;
    if (log_) log_->finish();
    // The pipeline's plugins point at the map: it moves out as a whole and outlives them.
    r_.belief = std::move(pipeline_.map);
    return std::move(r_);
  }

  const Simulation& sim_;
  const SimSettings& s_;
  AssembledPipeline truth_;  // the true map, costed: the oracle and the price of what is driven
  Oracle oracle_;
  AssembledPipeline pipeline_;
  HybridPipeline hybrid_;
  Judge judge_;
  PathFollower follower_;
  VehicleKinematics kinematics_;
  std::unique_ptr<perception::TerrainMapper> mapper_;
  std::optional<perception::SensorLogWriter> log_;
  std::mt19937_64 rng_;
  VehicleState state_;
  // What the mapping changed since the last delivery, per layer. The mapping writes the belief
  // at once (and marks it dirty); the costs catch up at the delivery.
  RegionChanges pending_;  // mapped since the last delivery
  inline static const std::vector<MapChange> kNoChanges;
  std::optional<double> driven_cost_ = 0.0;
  double lidar_ms_ = 0, mapping_ms_ = 0;
  double repair_ms_ = 0, expansions_ = 0;  // of the repair going on, over its ticks
  RunResult r_;
};

RunResult Simulation::run(const Pose2& start, const Pose2& goal, std::uint64_t seed,
                          const ProgressFn& progress) const {
  RunOptions options;
  options.progress = progress;
  return run(start, goal, seed, options);
}

RunResult Simulation::run(const Pose2& start, const Pose2& goal, std::uint64_t seed,
                          const RunOptions& options) const {
  return Trial(*this, start, goal, seed).run(options);
}

}  // namespace tp::sim
