#include "replay_output.hpp"

#include <cstdio>
#include <fstream>

#include "layer_preview.hpp"
#include "plan_figure.hpp"
#include "sample_stats.hpp"
#include "tick_profile_json.hpp"

namespace tp::rgator {

using nlohmann::json;

const std::vector<std::string>& measuredReplayFields() {
  static const std::vector<std::string> f{"planning_cpu_ms", "wall_time_s", "tick_ms",
                                          "real_time_factor", "clouds.ingest_ms"};
  return f;
}

namespace {

json pose(const Pose2& p) { return json::array({p.x, p.y, p.yaw}); }

json optionalNumber(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

Path drivenPath(const ReplayResult& r) {
  Path p;
  for (std::size_t i = 0; i < r.ticks.size(); i += 10) p.push_back({r.ticks[i].pose});
  if (!r.ticks.empty()) p.push_back({r.ticks.back().pose});
  return p;
}

}  // namespace

json replaySummary(const ReplayResult& r, const ReplayLog& log, const std::string& commit) {
  const onboard::OnboardRecord& rec = r.record;
  const double per_100m = r.path_length_m > 0 ? 100.0 * rec.repairs / r.path_length_m : 0.0;
  json events = json::array();
  for (const ReplayEvent& e : r.events)
    events.push_back({{"t", e.t}, {"kind", e.kind}, {"detail", e.detail}});
  const CloudCounts& c = r.clouds;
  return {
      {"outcome", r.outcome},
      {"failure_where", r.reason.empty() ? json(nullptr) : json{{"detail", r.reason}}},
      {"path_length_m", r.path_length_m},
      {"planning_cpu_ms", rec.planning_cpu_ms},
      {"log_time_s", r.log_time_s},
      {"wall_time_s", r.wall_time_s},
      {"real_time_factor", r.wall_time_s > 0 ? r.log_time_s / r.wall_time_s : 0.0},
      {"repairs", rec.repairs},
      {"reseeds", rec.reseeds},
      {"repairs_per_100m", per_100m},
      {"repair_failures", rec.repair_failures},
      {"tick_ms", hosts::tickProfileJson(rec.tick_ms)},
      {"plans", rec.planCount()},
      // A node keeps a window (ros.keep_s): the figures above cover the ticks from here on.
      {"forgotten_before_s", r.forgotten_before_s ? json(*r.forgotten_before_s) : json(nullptr)},
      {"clouds",
       {{"delivered", c.delivered},
        {"integrated", c.integrated},
        {"bad", c.bad},
        {"empty", c.empty},
        {"points", c.points},
        {"non_finite_dropped", c.non_finite},
        {"ingest_ms", hosts::sampleStatsJson(c.ingest_ms)}}},
      {"faults",
       {{"stale_stops", r.stale_stops},
        {"stopped_s", r.stopped_s},
        {"pose_jumps", r.pose_jumps},
        {"bad_clouds", c.bad},
        {"empty_clouds", c.empty},
        {"non_finite_points", c.non_finite}}},
      {"events", events},
      {"log", {{"path", log.path.string()}, {"format", log.format}}},
      {"prior", r.prior},
      {"start", pose(r.start)},
      {"goal", pose(r.goal)},
      {"commit", commit}};
}

json plansJson(const ReplayResult& r) {
  json plans = json::array();
  for (const onboard::PlanSnapshot& s : r.record.plans) {
    json path = json::array();
    for (const PathSample& p : s.path) path.push_back(pose(p.pose));
    plans.push_back({{"t", s.t},
                     {"action", s.action},
                     {"trigger", s.trigger},
                     {"repair_ms", optionalNumber(s.repair_ms)},
                     {"expansions", optionalNumber(s.expansions)},
                     {"path", path}});
  }
  return plans;
}

void writeTicksCsv(const ReplayResult& r, const std::filesystem::path& file) {
  std::ofstream out(file);
  out << "t_s,x_m,y_m,yaw_rad,command,action\n";
  char line[160];
  for (const ReplayTick& t : r.ticks) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%s,%s\n", t.t, t.pose.x, t.pose.y,
                  t.pose.yaw, t.stop ? "stop" : "drive", t.action.c_str());
    out << line;
  }
}

void writeReplayOutputs(const ReplayResult& r, const ReplayLog& log, const std::string& commit,
                        const std::filesystem::path& dir) {
  std::ofstream(dir / "summary.json") << replaySummary(r, log, commit).dump(2) << "\n";
  std::ofstream(dir / "plans.json") << plansJson(r).dump() << "\n";
  writeTicksCsv(r, dir / "ticks.csv");
  if (r.prior_map && r.prior_map->hasFloatLayer(layers::kElevation))
    hosts::writeFloatPreview(*r.prior_map, layers::kElevation, dir / "prior_elevation.png");
  if (!r.belief) return;
  if (r.belief->hasFloatLayer(layers::kElevation))
    hosts::writeFloatPreview(*r.belief, layers::kElevation, dir / "mapped_elevation.png");
  hosts::PlanFigure f;
  f.title = "Replay: the seed, every repair and the poses driven";
  char caption[200];
  std::snprintf(caption, sizeof caption,
                "%s after %.1f m and %.1f s of log; %d repairs, %d re-seeds", r.outcome.c_str(),
                r.path_length_m, r.log_time_s, r.record.repairs, r.record.reseeds);
  f.caption = caption;
  f.start = r.start;
  f.goal = r.goal;
  const auto& plans = r.record.plans;
  if (!plans.empty()) f.path = plans.back().path;
  for (std::size_t i = 0; i + 1 < plans.size(); ++i) f.superseded.push_back(plans[i].path);
  f.driven = drivenPath(r);
  hosts::writePlanFigure(*r.belief, f, dir / "plans.png");
}

}  // namespace tp::rgator
