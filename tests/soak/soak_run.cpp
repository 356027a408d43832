#include "soak_run.hpp"

#include <bit>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <utility>

#include "path_follower.hpp"
#include "recording_planner.hpp"
#include "resident_memory.hpp"
#include "tp/config/pipeline_config.hpp"
#include "tp/motion/path_primitive.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"
#include "tp/plan/stopwatch.hpp"
#include "tp/plugins/plugin_registry.hpp"
#include "vehicle_kinematics.hpp"

namespace tp::soak {

namespace {

constexpr double kRateHz = 100.0;  // SPEC §6: the loop ticks at 100 Hz simulated time
constexpr long kDigestEvery = 100;
// The pipeline's progress sample this far from the vehicle is a mismatch: the follower keeps
// within centimetres of the path, and samples are 5 cm apart.
constexpr double kProgressAstray_m = 0.5;
// The events' random stream, apart from the config's seed that the map and planners use.
constexpr std::uint64_t kEventStream = 0x50a4'0000'0000'0011ull;

// A loop around the map, one goal at each corner of its middle 60 %, each heading to the
// next: every leg is a new seed, and the vehicle never has to turn on the spot.
std::vector<Pose2> patrolGoals(const GridGeometry& g) {
  const Eigen::Vector2d lo = g.origin() + 0.2 * g.size(), hi = g.origin() + 0.8 * g.size();
  return {{lo.x(), lo.y(), 0.0},
          {hi.x(), lo.y(), 0.5 * M_PI},
          {hi.x(), hi.y(), M_PI},
          {lo.x(), hi.y(), -0.5 * M_PI}};
}

PipelineConfig loadConfig(const SoakOptions& o, PluginRegistry& registry) {
  registry.addDefaultDirectories();
  PipelineConfig config = loadPipelineConfig(o.config, registry);
  config.seed = o.seed;
  return config;
}

long warmupOf(const SoakOptions& o) {
  if (o.warmup_ticks >= 0) return o.warmup_ticks;
  return std::min(o.ticks, std::max(5000L, o.ticks / 10));
}

class Patrol {
 public:
  explicit Patrol(const SoakOptions& o)
      : o_(o),
        config_(loadConfig(o, registry_)),
        pipeline_(assemblePipeline(config_, registry_)),
        hybrid_(pipeline_, HybridParams::from(config_.hybrid)),
        world_(*pipeline_.map),
        goals_(patrolGoals(pipeline_.map->geometry())),
        events_(world_, o.events, o.seed ^ kEventStream, goals_),
        follower_(sim::FollowerParams{}, config_.vehicle.speed_mps),
        kinematics_(config_.vehicle, {sim::FollowerParams{}.acceleration_mps2,
                                      sim::FollowerParams{}.steering_rate_radps}),
        memory_(std::size_t(o.ticks / std::max(1L, o.sample_every)) + 2) {
    state_.pose = goals_[0];
    pipeline_.global_planner = planner_ =
        std::make_shared<RecordingPlanner>(pipeline_.global_planner);
  }

  SoakReport run() {
    const auto t0 = SteadyClock::now();
    r_.warmup_ticks = warmupOf(o_);
    r_.asan = underAddressSanitizer();
    r_.quarantine_allowance_kib = quarantineKib();
    r_.heap_bound_kib = o_.bound_kib;
    r_.bound_kib = o_.bound_kib + r_.quarantine_allowance_kib;
    seedTo(0.0, 1);
    memory_.sample(0);
    long k = 1;
    for (; k <= o_.ticks && r_.failure.empty(); ++k) step(k);
    r_.ticks = k - 1;
    r_.sim_time_s = double(r_.ticks) / kRateHz;
    r_.wall_s = msSince(t0) / 1e3;
    finish();
    return r_;
  }

 private:
  void step(long k) {
    const double t = double(k) / kRateHz;
    std::vector<MapChange> changes;
    if (t >= next_event_s_ - 1e-9) {
      changes = events_.next(hybrid_.committed(), hybrid_.progress(), state_.pose);
      r_.map_changes += long(changes.size());
      next_event_s_ += o_.events.period_s;
    }
    const auto t0 = SteadyClock::now();
    const TickResult res = hybrid_.tick(t, reported(), changes);
    book(res, msSince(t0));
    if (res.path_changed) follower_.reset(hybrid_.progress());
    if (hybrid_.stopped()) {
      if (res.action == HybridAction::stopped) noteStop(t, res);
      // Stopped safely: the vehicle stands, and asks again once the map has changed.
      state_.speed_mps = 0.0;
      if (!changes.empty()) seedTo(t, next_goal_);
    } else {
      stop_episode_ = false;
      drive(t);
    }
    checkVehicle(t);
    if (t - last_goal_s_ > o_.stall_s)
      return fail(t, "no goal reached for " + std::to_string(o_.stall_s) + " s");
    if (k % kDigestEvery == 0) mix(state_.pose);
    if (k % o_.sample_every == 0) memory_.sample(k);
    if (o_.progress_every > 0 && k % o_.progress_every == 0) progress(k, t);
  }

  // A stop is expected when the planner searched its whole budget and found no way out (posts
  // can wall the vehicle in until one goes away); any other stop is a fault of the pipeline.
  // A stop and the failed seeds that follow it while the vehicle waits are one episode.
  void noteStop(double t, const TickResult& res) {
    if (std::exchange(stop_episode_, true)) return;
    const bool searched = res.status.message.rfind("no repair and no global path: ", 0) == 0 &&
                          planner_->last().status.outcome == PlanOutcome::no_path;
    long& count = searched ? r_.safe_stops : r_.unexpected_stops;
    std::string& first = searched ? r_.first_safe_stop : r_.first_unexpected_stop;
    if (count++ == 0) first = "at t = " + std::to_string(t) + " s: " + stopDetail(res);
  }

  // Each episode of the body on a post, and of the pipeline's progress (the committed sample
  // it takes the vehicle to be at) away from the vehicle, is counted once, with the first kept.
  void checkVehicle(double t) {
    const Vehicle& v = config_.vehicle;
    const bool hit = world_.collides(state_.pose, v.footprint_length_m, v.footprint_width_m);
    if (hit && !in_collision_ && r_.collisions++ == 0)
      r_.first_collision = "at t = " + std::to_string(t) + " s: " + collisionDetail();
    in_collision_ = hit;
    const Path& path = hybrid_.committed();
    const double off =
        hybrid_.stopped() || path.empty()
            ? 0.0
            : (path[hybrid_.progress()].pose.position() - state_.pose.position()).norm();
    r_.progress_offset_max_m = std::max(r_.progress_offset_max_m, off);
    const bool astray = off > kProgressAstray_m;
    if (astray && !progress_astray_ && r_.progress_mismatches++ == 0)
      r_.first_progress_mismatch = "at t = " + std::to_string(t) + " s: " + progressDetail(off);
    progress_astray_ = astray;
  }

  std::string progressDetail(double off) const {
    const Path& path = hybrid_.committed();
    const std::size_t k = hybrid_.progress();
    char text[300];
    std::snprintf(text, sizeof text,
                  "the pipeline's progress is sample %zu of %zu (s = %.3f m, at (%.3f, %.3f)), "
                  "%.3f m from the vehicle at (%.3f, %.3f), which the follower has %.3f m off "
                  "the path; last action %s (%s)",
                  k, path.size(), path[k].s, path[k].pose.x, path[k].pose.y, off, state_.pose.x,
                  state_.pose.y, last_cross_track_m_, toString(last_action_),
                  last_trigger_.c_str());
    return text;
  }

  // The pose the pipeline is given. The kinematics integrate the yaw without wrapping it (as
  // the simulator hands it over); wrapped, the planner steers from the same heading bits the
  // path's samples carry (README.md, "Findings").
  Pose2 reported() const {
    Pose2 p = state_.pose;
    if (!o_.unwrapped_yaw) p.yaw = wrapAngle(p.yaw);
    return p;
  }

  // Follows the committed path for one tick; at a goal, seeds the leg to the next one.
  void drive(double t) {
    const double dt = 1.0 / kRateHz;
    sim::FollowState f;
    sim::DriveCommand c = follower_.command(hybrid_.committed(), state_, &f);
    last_cross_track_m_ = f.cross_track_m;
    last_heading_error_ = f.heading_error;
    r_.cross_track_max_m = std::max(r_.cross_track_max_m, std::abs(f.cross_track_m));
    if (f.arrived) {
      ++r_.goals_reached;
      last_goal_s_ = t;
      mix(state_.pose);
      if (!seedTo(t, (next_goal_ + 1) % goals_.size())) return;
      c = follower_.command(hybrid_.committed(), state_, &f);
    }
    state_ = kinematics_.step(state_, c, dt);
  }

  bool seedTo(double t, std::size_t goal) {
    next_goal_ = goal;
    const auto t0 = SteadyClock::now();
    const TickResult res = hybrid_.start(reported(), goals_[goal]);
    book(res, msSince(t0));
    follower_.reset(hybrid_.progress());
    if (!hybrid_.stopped()) return true;
    noteStop(t, res);
    return false;
  }

  void book(const TickResult& res, double ms) {
    if (res.action != HybridAction::none) last_action_ = res.action, last_trigger_ = res.trigger;
    switch (res.action) {
      case HybridAction::seeded:
        ++r_.seeds;
        break;
      case HybridAction::repaired:
        ++r_.repairs;
        break;
      case HybridAction::reseeded:
        ++r_.reseeds;
        break;
      case HybridAction::repairing:
        ++r_.repairing_ticks;
        break;
      default:
        break;
    }
    if (res.trigger.find("backtrack") != std::string::npos) ++r_.backtracks;
    tick_ms_sum_ += ms;
    ++tick_calls_;
    r_.tick_ms_max = std::max(r_.tick_ms_max, ms);
  }

  // Where the vehicle hit what, and whether the path it was driving was clear: a blocked
  // committed path is the pipeline's fault, a clear one the follower's tracking error.
  std::string collisionDetail() const {
    char text[700];
    const Pose2& p = state_.pose;
    const Path& path = hybrid_.committed();
    const std::size_t from = hybrid_.progress() > 0 ? hybrid_.progress() - 1 : 0;
    const std::size_t to = std::min(path.size() - 1, from + 40);
    const EdgeEvaluation e = pipeline_.evaluator->evaluate(primitiveAlong(path, from, to));
    const EdgeEvaluation at = pipeline_.evaluator->checkPose({p.x, p.y, wrapAngle(p.yaw)});
    // The committed path's own samples, each checked as a pose: the path was admitted by
    // evaluate() as a whole.
    int colliding_samples = 0;
    double path_clearance = INFINITY;
    const Vehicle& v = config_.vehicle;
    for (std::size_t i = from; i <= to; ++i) {
      if (!pipeline_.evaluator->checkPose(path[i].pose).admissible) ++colliding_samples;
      path_clearance = std::min(path_clearance, world_.clearance(path[i].pose, v.footprint_length_m,
                                                                 v.footprint_width_m, 0.5));
    }
    double nearest = INFINITY;
    Blocker post;
    for (const Blocker& b : world_.blockers())
      if (b.kind == Blocker::Kind::post && (b.centre - p.position()).norm() < nearest)
        nearest = (b.centre - p.position()).norm(), post = b;
    std::snprintf(
        text, sizeof text,
        "vehicle (%.3f, %.3f, %.3f), post (%.3f, %.3f) r %.3f m, %.3f m off the committed path "
        "(heading off by %.3f rad), which from the vehicle on is %s%s, though %d of its %zu "
        "samples there are inadmissible as poses (their least clearance %.3f m); the pose itself "
        "is %s for the evaluator; last action %s (%s)",
        p.x, p.y, wrapAngle(p.yaw), post.centre.x(), post.centre.y(), post.radius_m,
        last_cross_track_m_, last_heading_error_,
        e.admissible ? "clear" : "blocked: ", e.reason.c_str(), colliding_samples, to - from + 1,
        path_clearance, at.admissible ? "clear" : "in collision", toString(last_action_),
        last_trigger_.c_str());
    return text;
  }

  // Why the pipeline stopped, and what the global planner last returned: a path the
  // pipeline's re-check rejects is named by the stretch at fault.
  std::string stopDetail(const TickResult& res) const {
    std::string out = res.status.message;
    if (!res.trigger.empty()) out += "; trigger: " + res.trigger;
    if (!res.repair_failure.empty()) out += "; repair failure: " + res.repair_failure;
    const PlanResult& last = planner_->last();
    const Pose2 &a = planner_->lastRequest().start, &b = planner_->lastRequest().goal;
    out += "; the planner's last answer, from (" + std::to_string(a.x) + ", " +
           std::to_string(a.y) + ", " + std::to_string(a.yaw) + ") to (" + std::to_string(b.x) +
           ", " + std::to_string(b.y) + ", " + std::to_string(b.yaw) +
           "): " + toString(last.status.outcome);
    if (last.status.ok()) {
      const std::string why =
          firstRejectedStretch(last.path, pipeline_.primitives->lattice(), *pipeline_.evaluator);
      out += why.empty() ? ", every stretch admissible" : ", rejected at " + why;
    } else {
      out += " (" + last.status.message + ")";
    }
    return out;
  }

  void fail(double t, const std::string& why) {
    if (r_.failure.empty()) r_.failure = "at t = " + std::to_string(t) + " s: " + why;
  }

  // FNV-1a over the poses' bits.
  void mix(const Pose2& p) {
    for (double v : {p.x, p.y, p.yaw}) {
      std::uint64_t bits = std::bit_cast<std::uint64_t>(v);
      for (int i = 0; i < 8; ++i, bits >>= 8)
        digest_ = (digest_ ^ (bits & 0xff)) * 0x100000001b3ull;
    }
  }

  void progress(long k, double t) const {
    std::fprintf(stderr,
                 "soak: tick %ld (t = %.0f s): goals %ld, repairs %ld, reseeds %ld, map changes "
                 "%ld, rss %ld KiB\n",
                 k, t, r_.goals_reached, r_.repairs, r_.reseeds, r_.map_changes, residentKib());
  }

  void finish() {
    r_.rss = memory_.resident(r_.warmup_ticks);
    r_.heap = memory_.heap(r_.warmup_ticks);
    r_.rss_samples = long(memory_.size());
    if (!o_.samples_csv.empty()) memory_.writeCsv(o_.samples_csv);
    r_.rss_peak_kib = peakResidentKib();
    r_.blockers_added = events_.added();
    r_.blockers_removed = events_.removed();
    r_.placements_skipped = events_.skipped();
    r_.tick_ms_mean = tick_calls_ ? tick_ms_sum_ / double(tick_calls_) : 0.0;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016" PRIx64, digest_);
    r_.digest = hex;
    if (r_.failure.empty() && r_.unexpected_stops > 0)
      r_.failure = std::to_string(r_.unexpected_stops) +
                   " unexpected stops of the pipeline, the first " + r_.first_unexpected_stop;
    if (r_.failure.empty() && r_.collisions > 0)
      r_.failure = std::to_string(r_.collisions) + " collisions, the first " + r_.first_collision;
    if (r_.failure.empty() && r_.rss.growth() > r_.bound_kib)
      r_.failure = "resident memory grew by " + std::to_string(r_.rss.growth()) +
                   " KiB after the warm-up, beyond the bound of " + std::to_string(r_.bound_kib) +
                   " KiB";
    if (r_.failure.empty() && r_.heap.growth() > r_.heap_bound_kib)
      r_.failure = "the heap in use grew by " + std::to_string(r_.heap.growth()) +
                   " KiB after the warm-up, beyond the bound of " +
                   std::to_string(r_.heap_bound_kib) + " KiB";
  }

  const SoakOptions& o_;
  PluginRegistry registry_;
  PipelineConfig config_;
  AssembledPipeline pipeline_;
  HybridPipeline hybrid_;
  std::shared_ptr<RecordingPlanner> planner_;
  ChangingWorld world_;
  std::vector<Pose2> goals_;
  MapEvents events_;
  sim::PathFollower follower_;
  sim::VehicleKinematics kinematics_;
  ResidentMemoryLog memory_;
  sim::VehicleState state_;
  std::size_t next_goal_ = 1;
  double next_event_s_ = 0.0;
  double last_goal_s_ = 0.0;
  double last_cross_track_m_ = 0.0, last_heading_error_ = 0.0;
  HybridAction last_action_ = HybridAction::none;
  std::string last_trigger_;
  bool in_collision_ = false, progress_astray_ = false, stop_episode_ = false;
  double tick_ms_sum_ = 0.0;
  long tick_calls_ = 0;
  std::uint64_t digest_ = 0xcbf29ce484222325ull;
  SoakReport r_;
};

}  // namespace

SoakReport runSoak(const SoakOptions& options) {
  // Heap-held: the pipeline's plugins point into it, and it is large for a stack frame.
  auto patrol = std::make_unique<Patrol>(options);
  return patrol->run();
}

namespace {
// `prefix`_start_kib, _after_warmup_kib, _max_kib, _end_kib, _growth_kib, _slope_kib_per_1e5_ticks.
void addFigures(nlohmann::ordered_json& j, const std::string& prefix,
                const ResidentMemoryLog::Figures& f) {
  j[prefix + "_start_kib"] = f.start_kib;
  j[prefix + "_after_warmup_kib"] = f.after_warmup_kib;
  j[prefix + "_max_kib"] = f.max_kib;
  j[prefix + "_end_kib"] = f.end_kib;
  j[prefix + "_growth_kib"] = f.growth();
  j[prefix + "_slope_kib_per_1e5_ticks"] = f.slope_kib_per_1e5;
}
}  // namespace

nlohmann::ordered_json toJson(const SoakReport& r) {
  nlohmann::ordered_json j = {{"ok", r.failure.empty()},
                              {"failure", r.failure},
                              {"ticks", r.ticks},
                              {"sim_time_s", r.sim_time_s},
                              {"goals_reached", r.goals_reached},
                              {"seeds", r.seeds},
                              {"repairs", r.repairs},
                              {"reseeds", r.reseeds},
                              {"backtracks", r.backtracks},
                              {"repairing_ticks", r.repairing_ticks},
                              {"map_changes", r.map_changes},
                              {"blockers_added", r.blockers_added},
                              {"blockers_removed", r.blockers_removed},
                              {"placements_skipped", r.placements_skipped},
                              {"collisions", r.collisions},
                              {"cross_track_max_m", r.cross_track_max_m},
                              {"progress_mismatches", r.progress_mismatches},
                              {"progress_offset_max_m", r.progress_offset_max_m},
                              {"safe_stops", r.safe_stops},
                              {"unexpected_stops", r.unexpected_stops}};
  addFigures(j, "rss", r.rss);
  j["rss_peak_kib"] = r.rss_peak_kib;
  j["rss_samples"] = r.rss_samples;
  j["warmup_ticks"] = r.warmup_ticks;
  j["bound_kib"] = r.bound_kib;
  j["asan"] = r.asan;
  j["quarantine_allowance_kib"] = r.quarantine_allowance_kib;
  addFigures(j, "heap", r.heap);
  j["heap_bound_kib"] = r.heap_bound_kib;
  j["wall_s"] = r.wall_s;
  j["tick_ms_mean"] = r.tick_ms_mean;
  j["tick_ms_max"] = r.tick_ms_max;
  j["digest"] = r.digest;
  j["first_collision"] = r.first_collision;
  j["first_safe_stop"] = r.first_safe_stop;
  j["first_unexpected_stop"] = r.first_unexpected_stop;
  j["first_progress_mismatch"] = r.first_progress_mismatch;
  return j;
}

}  // namespace tp::soak
