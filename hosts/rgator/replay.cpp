#include "replay.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "onboard_stack.hpp"
#include "tp/diagnostics.hpp"
#include "tp/io/map_source.hpp"
#include "tp/io/native_map_io.hpp"
#include "tp/plan/stopwatch.hpp"

namespace tp::rgator {

const ConfigSection& replaySection() {
  static const ConfigSection s{"replay", &ReplayParams::schema()};
  return s;
}

ReplaySettings ReplaySettings::fromConfig(const PipelineConfig& c) {
  ReplaySettings s;
  s.replay = ReplayParams::fromParams(c.hostSection("replay"));
  s.mapping = perception::MappingParams::fromParams(c.hostSection("mapping"));
  const ParamValues& sim = c.hostSection("simulation");
  s.rate_hz = s.replay.rate_hz > 0 ? s.replay.rate_hz : sim.number("rate_hz");
  s.map_update_hz =
      s.replay.map_update_hz > 0 ? s.replay.map_update_hz : sim.number("map_update_hz");
  return s;
}

namespace {

// Inputs stamped up to a tick belong to it: a sensor stamps them at the tick's instant.
constexpr double kStampSlack_s = 1e-9;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

TerrainMap priorOf(const PipelineConfig& config, const ReplaySettings& s, const ReplayLog& log,
                   std::string& from) {
  const std::string& want = s.replay.prior;
  if (want == "log" && !log.prior_file)
    throw InputError(log.path.string() +
                     ": replay.prior is 'log' but the log carries no prior (prior.tpmap)");
  TerrainMap prior;
  if (want != "map" && log.prior_file) {
    prior = readNativeMap(*log.prior_file);
    from = "log";
  } else {
    prior = buildMap(config.map, config.seed);
    from = "map";
  }
  // A DEM prior knows no obstacles: say so, so that the costs see the ones the LiDAR finds.
  if (!prior.hasFloatLayer(layers::kOccupancy)) prior.addFloatLayer(layers::kOccupancy, 0.0f);
  return prior;
}

}  // namespace

Replay::Replay(const PipelineConfig& config, const PluginRegistry& registry, ReplayLog log)
    : config_(&config),
      registry_(&registry),
      settings_(ReplaySettings::fromConfig(config)),
      log_(std::move(log)) {}

Replay::~Replay() = default;

// One replay: the cursors into the log and the state carried from tick to tick.
class Replay::Run {
 public:
  explicit Run(const Replay& r) : c_(*r.config_), s_(r.settings_), log_(r.log_) {
    start_s_ = log_.start_s ? *log_.start_s : firstStamp();
    end_s_ = log_.end_s ? *log_.end_s : lastStamp();
    res_.start = startPose();
    if (log_.goal)
      res_.goal = *log_.goal;
    else if (c_.goal)
      res_.goal = *c_.goal;
    else
      throw InputError(log_.path.string() + ": no goal: the log has none and the config neither");
    res_.prior_map = std::make_shared<const TerrainMap>(priorOf(c_, s_, log_, res_.prior));
    stack_ = std::make_unique<onboard::OnboardStack>(c_, *r.registry_, TerrainMap(*res_.prior_map),
                                                     s_.mapping);
  }

  ReplayResult go(const ReplayOptions& options) {
    const auto wall0 = SteadyClock::now();
    last_cloud_s_ = start_s_;
    pose_ = res_.start;
    ingestUntil(start_s_);  // what the vehicle saw standing, before it planned
    const TickResult seeded = stack_->start(res_.start, res_.goal, start_s_);
    if (stack_->hybrid().stopped())
      return finish(wall0, "no initial path: " + seeded.status.message);
    const double dt = 1.0 / s_.rate_hz;
    double next_update = start_s_ + 1.0 / s_.map_update_hz;
    const auto paced0 = SteadyClock::now();
    for (long k = 1;; ++k) {
      const double t = start_s_ + k * dt;
      if (t > end_s_ + kStampSlack_s) break;
      ingestUntil(t);
      const bool deliver = t >= next_update - 1e-9;
      if (deliver) next_update += 1.0 / s_.map_update_hz;
      deliver_owed_ = deliver_owed_ || deliver;
      advancePoses(t);
      if (options.realtime)
        std::this_thread::sleep_until(paced0 + std::chrono::duration_cast<SteadyClock::duration>(
                                                   std::chrono::duration<double>(t - start_s_)));
      if (staleAt(t)) {
        res_.stopped_s += dt;
        res_.ticks.push_back({t, pose_, true, "paused"});
        continue;
      }
      if (!tick(t)) return finish(wall0, "the pipeline stopped: " + status_);
    }
    return finish(wall0, "");
  }

 private:
  double firstStamp() const {
    if (!log_.poses.empty()) return log_.poses.front().stamp_s;
    return log_.clouds.empty() ? 0.0 : log_.clouds.front().stamp_s;
  }

  double lastStamp() const {
    double t = start_s_;
    if (!log_.poses.empty()) t = std::max(t, log_.poses.back().stamp_s);
    if (!log_.clouds.empty()) t = std::max(t, log_.clouds.back().stamp_s);
    if (!log_.soil.empty()) t = std::max(t, log_.soil.back().stamp_s);
    return t;
  }

  // The log's start, else the last pose at or before the first tick, else the first pose.
  Pose2 startPose() const {
    if (log_.start) return *log_.start;
    if (log_.poses.empty())
      throw InputError(log_.path.string() + ": no start: the log has neither a start nor poses");
    const perception::LoggedPose* p = &log_.poses.front();
    for (const perception::LoggedPose& q : log_.poses)
      if (q.stamp_s <= start_s_) p = &q;
    return {p->x, p->y, p->yaw};
  }

  // Clouds and sightings stamped up to `t`, in stamp order; at one stamp they alternate,
  // cloud first, as a sensor head delivers a revolution and its sighting.
  void ingestUntil(double t) {
    for (;;) {
      const bool cloud = ci_ < log_.clouds.size() && log_.clouds[ci_].stamp_s <= t + kStampSlack_s;
      const bool soil = si_ < log_.soil.size() && log_.soil[si_].stamp_s <= t + kStampSlack_s;
      if (!cloud && !soil) return;
      bool take_cloud = cloud;
      if (cloud && soil) {
        const double a = log_.clouds[ci_].stamp_s, b = log_.soil[si_].stamp_s;
        take_cloud = a < b || (a == b && !last_was_cloud_);
      }
      last_was_cloud_ = take_cloud;
      if (take_cloud)
        ingestCloud(ci_++, t);
      else
        ingestSoil(si_++, t);
    }
  }

  void ingestCloud(std::size_t i, double t) {
    const ReplayLog::Stamped& at = log_.clouds[i];
    const std::string where = at.name + " (t = " + num(at.stamp_s) + " s)";
    ++res_.clouds.delivered;
    const auto t0 = SteadyClock::now();
    CloudLoad c;
    try {
      c = log_.load_cloud(i);
    } catch (const InputError& e) {  // the choice: skip it, say so, keep going (README.md)
      ++res_.clouds.bad;
      event(t, "bad_cloud", std::string(e.what()) + " (t = " + num(at.stamp_s) + " s): skipped");
      return;
    }
    if (c.non_finite > 0) {
      res_.clouds.non_finite += c.non_finite;
      event(t, "non_finite_points",
            where + ": " + std::to_string(c.non_finite) + " of " +
                std::to_string(c.non_finite + c.scan.cloud.size()) +
                " points have a NaN or infinite coordinate: dropped");
    }
    if (c.scan.cloud.empty()) {
      ++res_.clouds.empty;
      event(t, "empty_cloud", where + ": no usable point: skipped");
      return;
    }
    stack_->integrate(c.scan);
    res_.clouds.ingest_ms.push_back(msSince(t0));
    ++res_.clouds.integrated;
    res_.clouds.points += c.scan.cloud.size();
    last_cloud_s_ = std::max(last_cloud_s_, at.stamp_s);
    last_cloud_name_ = at.name;
  }

  void ingestSoil(std::size_t i, double) {
    stack_->observeSoil(log_.load_soil(i, stack_->belief()));
  }

  // The last pose logged before the tick (a pose stamped at the tick is where the vehicle got
  // to during it); a jump between consecutive poses is noted for the tick.
  void advancePoses(double t) {
    while (pi_ < log_.poses.size() && log_.poses[pi_].stamp_s < t) {
      const perception::LoggedPose& p = log_.poses[pi_];
      if (pi_ > 0) checkJump(log_.poses[pi_ - 1], p, t);
      const Pose2 next{p.x, p.y, p.yaw};
      if (p.stamp_s >= start_s_) res_.path_length_m += (next.position() - pose_.position()).norm();
      pose_ = next;
      ++pi_;
    }
  }

  void checkJump(const perception::LoggedPose& a, const perception::LoggedPose& b, double t) {
    const double d = std::hypot(b.x - a.x, b.y - a.y);
    const double turn = std::abs(std::remainder(b.yaw - a.yaw, 2.0 * M_PI));
    if (d <= s_.replay.pose_jump_m && turn <= s_.replay.pose_jump_rad) return;
    ++res_.pose_jumps;
    jump_pending_ = true;
    event(t, "pose_jump",
          log_.poses_name + ": the pose at t = " + num(b.stamp_s) + " s is " + num(d) + " m and " +
              num(turn) + " rad from the one at t = " + num(a.stamp_s) + " s (replay.pose_jump_m " +
              num(s_.replay.pose_jump_m) + " m, pose_jump_rad " + num(s_.replay.pose_jump_rad) +
              " rad): re-seeding from it");
  }

  bool staleAt(double t) {
    const bool stale = t - last_cloud_s_ > s_.replay.stale_cloud_timeout_s;
    if (stale && !stale_) {
      ++res_.stale_stops;
      event(t, "stale_clouds",
            "no usable cloud for " + num(t - last_cloud_s_) +
                " s (last: " + (last_cloud_name_.empty() ? std::string("none") : last_cloud_name_) +
                " at t = " + num(last_cloud_s_) + " s; replay.stale_cloud_timeout_s " +
                num(s_.replay.stale_cloud_timeout_s) + " s): vehicle commanded to stop");
    } else if (!stale && stale_) {
      event(t, "clouds_resumed",
            last_cloud_name_ + " at t = " + num(last_cloud_s_) + " s: planning resumes");
    }
    stale_ = stale;
    return stale;
  }

  bool tick(double t) {
    TickResult r;
    if (jump_pending_) {
      r = stack_->reseedFrom(t, pose_, "pose_jump");
      jump_pending_ = false;
    } else {
      r = stack_->tick(t, pose_, deliver_owed_);
      deliver_owed_ = false;
    }
    const bool stopped = stack_->hybrid().stopped();
    res_.ticks.push_back({t, pose_, stopped, toString(r.action)});
    status_ = r.status.message;
    return !stopped;
  }

  void event(double t, const char* kind, std::string detail) {
    res_.events.push_back({t, kind, std::move(detail)});
  }

  ReplayResult finish(SteadyClock::time_point wall0, std::string failure) {
    if (!failure.empty()) {
      res_.outcome = "planner_failed";
      res_.reason = std::move(failure);
    }
    res_.record = stack_->takeRecord();
    res_.log_time_s = (res_.ticks.empty() ? start_s_ : res_.ticks.back().t) - start_s_;
    res_.wall_time_s = msSince(wall0) / 1e3;
    res_.belief = std::shared_ptr<const TerrainMap>(stack_->releaseBelief());
    return std::move(res_);
  }

  const PipelineConfig& c_;
  const ReplaySettings& s_;
  const ReplayLog& log_;
  double start_s_ = 0, end_s_ = 0;
  std::unique_ptr<onboard::OnboardStack> stack_;
  std::size_t ci_ = 0, si_ = 0, pi_ = 0;  // the next cloud, sighting and pose
  bool last_was_cloud_ = false;
  Pose2 pose_;
  double last_cloud_s_ = 0;
  std::string last_cloud_name_;
  bool stale_ = false, jump_pending_ = false, deliver_owed_ = false;
  std::string status_;
  ReplayResult res_;
};

ReplayResult Replay::run(const ReplayOptions& options) { return Run(*this).go(options); }

}  // namespace tp::rgator
