#pragma once

#include <memory>
#include <string>

#include "onboard_stack.hpp"
#include "replay.hpp"

namespace tp::rgator {

// One replay of a log, tick by tick: the cursors into the log and the state carried from tick
// to tick (README.md, "The loop"). Replay runs it over a whole log; the ROS node runs it on a
// log that grows while it runs: tick(k) reads only inputs stamped up to tick k, so the log may
// grow between ticks as long as what is stamped up to a tick is in before the tick.
class ReplayRun {
 public:
  // Throws InputError for a log without a goal when the config has none, a prior the log
  // lacks, or a config the pipeline cannot be assembled from. `log` must outlive the run.
  ReplayRun(const PipelineConfig& config, const PluginRegistry& registry,
            const ReplaySettings& settings, const ReplayLog& log);
  ~ReplayRun();
  ReplayRun(const ReplayRun&) = delete;
  ReplayRun& operator=(const ReplayRun&) = delete;

  double startTime() const { return start_s_; }
  double endTime() const { return end_s_; }
  double tickTime(long k) const { return start_s_ + double(k) * (1.0 / s_.rate_hz); }

  // Maps what is stamped up to the start (what the vehicle saw standing) and seeds. False when
  // there is no initial path (failure() says why).
  bool begin();
  // Tick k >= 1, at tickTime(k). False when the pipeline stopped (failure() says why).
  bool tick(long k);

  const std::string& failure() const { return failure_; }
  const onboard::OnboardStack& stack() const { return *stack_; }
  // What the run found so far (events, ticks, clouds); the record and belief come at finish().
  const ReplayResult& progress() const { return res_; }
  // Ends the run: the record and the belief move into the result; the run must not be used
  // afterwards.
  ReplayResult finish(double wall_time_s);

  // For a run that lasts hours (the ROS node): drops the figures of what happened before `t`
  // (ticks, events, cloud ingestion times, plans but the last, each module's tick timings
  // beyond the newest `max_samples`); counts and the decisions to come are unchanged.
  void forgetBefore(double t, std::size_t max_samples);
  // The cursors into the log: the next pose and cloud a tick takes (absolute indices).
  std::size_t nextPose() const { return pi_; }
  std::size_t nextCloud() const { return ci_; }

 private:
  std::size_t cloudsEnd() const { return log_.clouds_forgotten + log_.clouds.size(); }
  std::size_t posesEnd() const { return log_.poses_forgotten + log_.poses.size(); }
  const ReplayLog::Stamped& cloudAt(std::size_t i) const {
    return log_.clouds[i - log_.clouds_forgotten];
  }
  const perception::LoggedPose& poseAt(std::size_t i) const {
    return log_.poses[i - log_.poses_forgotten];
  }
  double firstStamp() const;
  double lastStamp() const;
  Pose2 startPose() const;
  void ingestUntil(double t);
  void ingestCloud(std::size_t i, double t);
  void advancePoses(double t);
  void checkJump(const perception::LoggedPose& a, const perception::LoggedPose& b, double t);
  bool staleAt(double t);
  bool takeGoals(double t);
  bool tickPlanner(double t);
  void event(double t, const char* kind, std::string detail);

  const PipelineConfig& c_;
  const ReplaySettings& s_;
  const ReplayLog& log_;
  double start_s_ = 0, end_s_ = 0;
  std::unique_ptr<onboard::OnboardStack> stack_;
  std::size_t ci_ = 0, si_ = 0, pi_ = 0, gi_ = 0;  // the next cloud, sighting, pose and goal
  bool last_was_cloud_ = false;
  Pose2 pose_;
  double last_cloud_s_ = 0, next_update_s_ = 0;
  std::string last_cloud_name_;
  bool stale_ = false, jump_pending_ = false, deliver_owed_ = false, goal_pending_ = false;
  std::string status_, failure_;
  ReplayResult res_;
  std::vector<double> ingest_stamps_;  // of res_.clouds.ingest_ms, for forgetBefore
};

}  // namespace tp::rgator
