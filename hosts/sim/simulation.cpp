#include "simulation.hpp"

#include <cmath>

#include "onboard_stack.hpp"
#include "path_follower.hpp"
#include "prior_map.hpp"
#include "sensor_log.hpp"
#include "sim_random.hpp"
#include "tp/motion/state_lattice.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"
#include "tp/plan/stopwatch.hpp"
#include "tp/search/lattice_astar.hpp"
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

// A config for pricing motion on the true map: the same cost terms, primitives and vehicle,
// no planners.
PipelineConfig oracleConfig(const PipelineConfig& c) {
  PipelineConfig o = c;
  o.global_planner.reset();
  o.local_repairer.reset();
  return o;
}

}  // namespace

// One trial: the state the loop carries from tick to tick. The world's side (truth, LiDAR,
// judge, follower, kinematics, oracle) lives here; the vehicle's side (mapping, pending
// changes, planner, bookkeeping) is the OnboardStack, which the RGator host's replay shares.
class Simulation::Trial {
 public:
  Trial(const Simulation& sim, const Pose2& start, const Pose2& goal, std::uint64_t seed)
      : sim_(sim),
        s_(sim.settings_),
        truth_(assemblePipeline(oracleConfig(*sim.config_), *sim.registry_,
                                TerrainMap(sim.world_->map()))),
        oracle_(runOracle(start, goal)),
        onboard_(*sim.config_, *sim.registry_, TerrainMap(sim.prior_),
                 sim.lidar_ ? std::optional(s_.mapping) : std::nullopt),
        judge_(sim.world_->map(), sim.config_->vehicle, s_.judge),
        follower_(s_.follower, sim.config_->vehicle.speed_mps),
        kinematics_(sim.config_->vehicle,
                    {s_.follower.acceleration_mps2, s_.follower.steering_rate_radps}),
        rng_(streamSeed(seed, kSensorStream)) {
    r_.seed = seed;
    r_.start = start;
    r_.goal = goal;
    state_.pose = start;
  }

  RunResult run(const RunOptions& options) {
    const auto t0 = SteadyClock::now();
    if (!options.record_dir.empty()) startLog(options);
    const ProgressFn& progress = options.progress;
    // The vehicle looks around before it plans; the clock starts when it sets off.
    for (int k = 0; k < s_.simulation.initial_scans; ++k) sense(0.0);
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
      last_tick_s_ = t;
      if (!tick(t, deliver) || !drive(t, dt)) break;
      if (t > horizon) {
        end(Outcome::timeout, "simulated time beyond " + std::to_string(horizon) + " s");
        break;
      }
      if (onboard_.record().planning_cpu_ms > 1e3 * s_.judge.planning_time_limit_s) {
        end(Outcome::timeout, "planning time beyond the limit");
        break;
      }
      if (progress && t >= next_progress) {
        progress(t, (state_.pose.position() - r_.goal.position()).norm(),
                 onboard_.record().repairs);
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
    onboard_.integrate(scan);
    onboard_.observeSoil(soil);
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

  bool seed() {
    const TickResult res = onboard_.start(r_.start, r_.goal);
    recordLidar();
    if (onboard_.hybrid().stopped()) {
      end(Outcome::planner_failed, "no initial path: " + res.status.message);
      return false;
    }
    return true;
  }

  // `deliver`: hand the changes mapped since the last delivery to the planner.
  bool tick(double t, bool deliver) {
    const TickResult res = onboard_.tick(t, state_.pose, deliver);
    recordLidar();
    if (res.path_changed) follower_.reset(onboard_.hybrid().progress());
    if (onboard_.hybrid().stopped()) {
      end(Outcome::planner_failed, "the pipeline stopped: " + res.status.message);
      return false;
    }
    return true;
  }

  // The emulator's share of the tick, beside the stack's own figures.
  void recordLidar() {
    lidar_tick_ms_.push_back(lidar_ms_);
    lidar_ms_ = 0;
  }

  bool drive(double t, double dt) {
    FollowState f;
    const DriveCommand c = follower_.command(onboard_.hybrid().committed(), state_, &f);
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

  void startLog(const RunOptions& options) {
    log_.emplace(options.record_dir, options.record_meta);
    const TerrainMap& truth = sim_.world_->map();
    log_->setSoilGrid(truth.geometry(), truth.labelLayer(layers::kSoilLabel).legend);
    log_->setPrior(sim_.prior_);
  }

  // What a replay needs to feed the stack the same calls at the same ticks (sensor_log.hpp).
  nlohmann::json onboardMeta() const {
    return {{"rate_hz", s_.simulation.rate_hz},
            {"map_update_hz", s_.simulation.map_update_hz},
            {"initial_scans", sim_.lidar_ ? s_.simulation.initial_scans : 0},
            {"start", {r_.start.x, r_.start.y, r_.start.yaw}},
            {"goal", {r_.goal.x, r_.goal.y, r_.goal.yaw}},
            {"start_s", 0.0},
            {"end_s", last_tick_s_}};
  }

  void end(Outcome o, std::string reason) {
    r_.outcome = o;
    r_.reason = std::move(reason);
  }

  struct Oracle {
    bool run = false, feasible = false;
    std::optional<double> cost;
  };

  // Before the planner's pipeline exists: the search's nodes and queue
  // are freed before the belief, the mapping and the trees take theirs.
  Oracle runOracle(const Pose2& start, const Pose2& goal) const {
    if (!s_.simulation.oracle || !truth_.primitives) return {};
    const StateLattice& lattice = truth_.primitives->lattice();
    const Eigen::Vector2d a = start.position(), b = goal.position();
    const double budget = s_.simulation.oracle_slack * (b - a).norm() + 10.0;
    const search::LatticeRegion inside = [&](const LatticeState& s) {
      const Eigen::Vector2d p = lattice.pose(s).position();
      return (p - a).norm() + (p - b).norm() <= budget;
    };
    const auto found = search::latticeAStar(lattice, *truth_.evaluator, lattice.nearestState(start),
                                            {{lattice.nearestState(goal), 0.0}}, inside);
    Oracle o{true, found.found(), std::nullopt};
    if (found.found()) o.cost = found.cost;
    return o;
  }

  RunResult finish(SteadyClock::time_point t0) {
    onboard::OnboardRecord rec = onboard_.takeRecord();
    r_.planning_cpu_ms = rec.planning_cpu_ms;
    r_.repairs = rec.repairs;
    r_.reseeds = rec.reseeds;
    r_.repair_failures = std::move(rec.repair_failures);
    r_.tick_ms = std::move(rec.tick_ms);
    r_.tick_ms["lidar"] = std::move(lidar_tick_ms_);
    r_.plans = std::move(rec.plans);
    r_.path_length_m = state_.odometer_m;
    r_.path_cost = driven_cost_;
    r_.sim_time_s = r_.trajectory.empty() ? 0.0 : r_.trajectory.back().t;
    r_.wall_time_s = msSince(t0) / 1e3;
    r_.oracle_run = oracle_.run;
    r_.feasible = oracle_.feasible;
    r_.oracle_cost = oracle_.cost;
    if (log_) {
      log_->addMeta("onboard", onboardMeta());
      log_->finish();
    }
    // The pipeline's plugins point at the map: it moves out as a whole and outlives them.
    r_.belief = onboard_.releaseBelief();
    return std::move(r_);
  }

  const Simulation& sim_;
  const SimSettings& s_;
  AssembledPipeline truth_;  // the true map, costed: the oracle and the price of what is driven
  Oracle oracle_;
  onboard::OnboardStack onboard_;
  Judge judge_;
  PathFollower follower_;
  VehicleKinematics kinematics_;
  std::optional<perception::SensorLogWriter> log_;
  std::mt19937_64 rng_;
  VehicleState state_;
  std::optional<double> driven_cost_ = 0.0;
  double lidar_ms_ = 0;
  std::vector<double> lidar_tick_ms_;  // per tick, like the stack's figures
  double last_tick_s_ = 0;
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
