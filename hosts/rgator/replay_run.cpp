#include "replay_run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tp/diagnostics.hpp"
#include "tp/io/map_source.hpp"
#include "tp/io/native_map_io.hpp"
#include "tp/plan/stopwatch.hpp"

namespace tp::rgator {

namespace {

// Inputs stamped up to a tick belong to it: a sensor stamps them at the tick's instant.
constexpr double kStampSlack_s = 1e-9;

// Drops the entries stamped before `t` from the front of a vector in time order; how many.
template <class Stamped>
std::size_t dropBefore(std::vector<Stamped>& v, double t) {
  const auto keep = std::find_if(v.begin(), v.end(), [t](const Stamped& e) { return e.t >= t; });
  const auto n = std::size_t(keep - v.begin());
  v.erase(v.begin(), keep);
  return n;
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

ReplayRun::ReplayRun(const PipelineConfig& config, const PluginRegistry& registry,
                     const ReplaySettings& settings, const ReplayLog& log)
    : c_(config), s_(settings), log_(log) {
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
  stack_ = std::make_unique<onboard::OnboardStack>(c_, registry, TerrainMap(*res_.prior_map),
                                                   s_.mapping);
}

ReplayRun::~ReplayRun() = default;

bool ReplayRun::begin() {
  last_cloud_s_ = start_s_;
  pose_ = res_.start;
  ingestUntil(start_s_);
  next_update_s_ = start_s_ + 1.0 / s_.map_update_hz;
  const TickResult seeded = stack_->start(res_.start, res_.goal, start_s_);
  if (!stack_->hybrid().stopped()) return true;
  failure_ = "no initial path: " + seeded.status.message;
  return false;
}

bool ReplayRun::tick(long k) {
  const double t = tickTime(k);
  ingestUntil(t);
  const bool deliver = t >= next_update_s_ - 1e-9;
  if (deliver) next_update_s_ += 1.0 / s_.map_update_hz;
  deliver_owed_ = deliver_owed_ || deliver;
  advancePoses(t);
  goal_pending_ = takeGoals(t) || goal_pending_;
  if (staleAt(t)) {
    res_.stopped_s += 1.0 / s_.rate_hz;
    res_.ticks.push_back({t, pose_, true, "paused"});
    return true;
  }
  if (goal_pending_) {
    // A new goal seeds from where the vehicle is, as a pose jump does; the changes mapped so
    // far go into the costs first.
    const TickResult r = stack_->start(pose_, res_.goal, t);
    goal_pending_ = jump_pending_ = deliver_owed_ = false;
    res_.ticks.push_back({t, pose_, stack_->hybrid().stopped(), toString(r.action)});
    status_ = r.status.message;
    if (!stack_->hybrid().stopped()) failure_.clear();
  } else if (!tickPlanner(t)) {
    failure_ = "the pipeline stopped: " + status_;
    return false;
  }
  if (!stack_->hybrid().stopped()) return true;
  failure_ = "no path to the new goal: " + status_;
  return false;
}

double ReplayRun::firstStamp() const {
  if (!log_.poses.empty()) return log_.poses.front().stamp_s;
  return log_.clouds.empty() ? 0.0 : log_.clouds.front().stamp_s;
}

double ReplayRun::lastStamp() const {
  double t = start_s_;
  if (!log_.poses.empty()) t = std::max(t, log_.poses.back().stamp_s);
  if (!log_.clouds.empty()) t = std::max(t, log_.clouds.back().stamp_s);
  if (!log_.soil.empty()) t = std::max(t, log_.soil.back().stamp_s);
  return t;
}

// The log's start, else the last pose at or before the first tick, else the first pose.
Pose2 ReplayRun::startPose() const {
  if (log_.start) return *log_.start;
  if (log_.poses.empty())
    throw InputError(log_.path.string() + ": no start: the log has neither a start nor poses");
  const perception::LoggedPose* p = &log_.poses.front();
  for (const perception::LoggedPose& q : log_.poses)
    if (q.stamp_s <= start_s_) p = &q;
  return {p->x, p->y, p->yaw};
}

// Clouds and sightings stamped up to `t`, in stamp order; at one stamp they alternate, cloud
// first, as a sensor head delivers a revolution and its sighting.
void ReplayRun::ingestUntil(double t) {
  for (;;) {
    const bool cloud = ci_ < cloudsEnd() && cloudAt(ci_).stamp_s <= t + kStampSlack_s;
    const bool soil = si_ < log_.soil.size() && log_.soil[si_].stamp_s <= t + kStampSlack_s;
    if (!cloud && !soil) return;
    bool take_cloud = cloud;
    if (cloud && soil) {
      const double a = cloudAt(ci_).stamp_s, b = log_.soil[si_].stamp_s;
      take_cloud = a < b || (a == b && !last_was_cloud_);
    }
    last_was_cloud_ = take_cloud;
    if (take_cloud)
      ingestCloud(ci_++, t);
    else
      stack_->observeSoil(log_.load_soil(si_++, stack_->belief()));
  }
}

void ReplayRun::ingestCloud(std::size_t i, double t) {
  const ReplayLog::Stamped& at = cloudAt(i);
  const std::string where = at.name + " (t = " + messageNumber(at.stamp_s) + " s)";
  ++res_.clouds.delivered;
  const auto t0 = SteadyClock::now();
  CloudLoad c;
  try {
    c = log_.load_cloud(i);
  } catch (const InputError& e) {  // the choice: skip it, say so, keep going (README.md)
    ++res_.clouds.bad;
    event(t, "bad_cloud",
          std::string(e.what()) + " (t = " + messageNumber(at.stamp_s) + " s): skipped");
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
  ingest_stamps_.push_back(t);
  ++res_.clouds.integrated;
  res_.clouds.points += c.scan.cloud.size();
  last_cloud_s_ = std::max(last_cloud_s_, at.stamp_s);
  last_cloud_name_ = at.name;
}

// The last pose logged before the tick (a pose stamped at the tick is where the vehicle got to
// during it); a jump between consecutive poses is noted for the tick.
void ReplayRun::advancePoses(double t) {
  while (pi_ < posesEnd() && poseAt(pi_).stamp_s < t) {
    const perception::LoggedPose& p = poseAt(pi_);
    if (pi_ > 0) checkJump(poseAt(pi_ - 1), p, t);
    const Pose2 next{p.x, p.y, p.yaw};
    if (p.stamp_s >= start_s_) res_.path_length_m += (next.position() - pose_.position()).norm();
    pose_ = next;
    ++pi_;
  }
}

void ReplayRun::checkJump(const perception::LoggedPose& a, const perception::LoggedPose& b,
                          double t) {
  const double d = std::hypot(b.x - a.x, b.y - a.y);
  const double turn = std::abs(std::remainder(b.yaw - a.yaw, 2.0 * M_PI));
  if (d <= s_.replay.pose_jump_m && turn <= s_.replay.pose_jump_rad) return;
  ++res_.pose_jumps;
  jump_pending_ = true;
  event(t, "pose_jump",
        log_.poses_name + ": the pose at t = " + messageNumber(b.stamp_s) + " s is " +
            messageNumber(d) + " m and " + messageNumber(turn) +
            " rad from the one at t = " + messageNumber(a.stamp_s) + " s (replay.pose_jump_m " +
            messageNumber(s_.replay.pose_jump_m) + " m, pose_jump_rad " +
            messageNumber(s_.replay.pose_jump_rad) + " rad): re-seeding from it");
}

bool ReplayRun::staleAt(double t) {
  const bool stale = t - last_cloud_s_ > s_.replay.stale_cloud_timeout_s;
  if (stale && !stale_) {
    ++res_.stale_stops;
    event(t, "stale_clouds",
          "no usable cloud for " + messageNumber(t - last_cloud_s_) +
              " s (last: " + (last_cloud_name_.empty() ? std::string("none") : last_cloud_name_) +
              " at t = " + messageNumber(last_cloud_s_) + " s; replay.stale_cloud_timeout_s " +
              messageNumber(s_.replay.stale_cloud_timeout_s) + " s): vehicle commanded to stop");
  } else if (!stale && stale_) {
    event(t, "clouds_resumed",
          last_cloud_name_ + " at t = " + messageNumber(last_cloud_s_) + " s: planning resumes");
  }
  stale_ = stale;
  return stale;
}

// The goals stamped up to the tick; true when the goal changed.
bool ReplayRun::takeGoals(double t) {
  bool changed = false;
  while (gi_ < log_.later_goals.size() && log_.later_goals[gi_].stamp_s <= t + kStampSlack_s) {
    res_.goal = log_.later_goals[gi_++].goal;
    event(t, "new_goal",
          "goal (" + messageNumber(res_.goal.x) + ", " + messageNumber(res_.goal.y) + ", " +
              messageNumber(res_.goal.yaw) + "): seeding to it from the vehicle's pose");
    changed = true;
  }
  return changed;
}

bool ReplayRun::tickPlanner(double t) {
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

void ReplayRun::event(double t, const char* kind, std::string detail) {
  res_.events.push_back({t, kind, std::move(detail)});
}

void ReplayRun::forgetBefore(double t, std::size_t max_samples) {
  dropBefore(res_.ticks, t);
  res_.events_forgotten += dropBefore(res_.events, t);
  const auto n =
      std::lower_bound(ingest_stamps_.begin(), ingest_stamps_.end(), t) - ingest_stamps_.begin();
  ingest_stamps_.erase(ingest_stamps_.begin(), ingest_stamps_.begin() + n);
  res_.clouds.ingest_ms.erase(res_.clouds.ingest_ms.begin(), res_.clouds.ingest_ms.begin() + n);
  stack_->forgetRecordBefore(t, max_samples);
  res_.forgotten_before_s = t;
}

ReplayResult ReplayRun::finish(double wall_time_s) {
  if (!failure_.empty()) {
    res_.outcome = "planner_failed";
    res_.reason = failure_;
  }
  res_.record = stack_->takeRecord();
  res_.log_time_s = (res_.ticks.empty() ? start_s_ : res_.ticks.back().t) - start_s_;
  res_.wall_time_s = wall_time_s;
  res_.belief = std::shared_ptr<const TerrainMap>(stack_->releaseBelief());
  return std::move(res_);
}

}  // namespace tp::rgator
