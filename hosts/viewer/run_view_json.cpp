#include "run_view_json.hpp"

#include <cmath>

namespace tp::viewer {

using nlohmann::json;

namespace {

// JSON numbers with the precision a viewer needs: mm for positions, 0.1 us for timings.
double rounded(double v, double quantum) { return std::round(v / quantum) * quantum; }

json roundedArray(const std::vector<double>& v, double quantum) {
  json a = json::array();
  for (double x : v) a.push_back(rounded(x, quantum));
  return a;
}

json pathJson(const Path& path) {
  json x = json::array(), y = json::array(), reverse = json::array();
  bool any_reverse = false;
  for (const PathSample& s : path) {
    x.push_back(rounded(s.pose.x, 1e-3));
    y.push_back(rounded(s.pose.y, 1e-3));
    reverse.push_back(s.reverse ? 1 : 0);
    any_reverse = any_reverse || s.reverse;
  }
  json p = {{"x", x}, {"y", y}};
  if (any_reverse) p["reverse"] = reverse;
  return p;
}

json poseJson(const Pose2& p) { return json::array({p.x, p.y, p.yaw}); }

}  // namespace

std::size_t tickIndex(double t, double rate_hz) {
  return std::size_t(std::max(0.0, std::round(t * rate_hz)));
}

json plansJson(const sim::RunResult& r, double rate_hz) {
  const auto total = r.tick_ms.find("total");
  json plans = json::array();
  for (std::size_t i = 0; i < r.plans.size(); ++i) {
    const sim::PlanSnapshot& p = r.plans[i];
    const std::size_t tick = tickIndex(p.t, rate_hz);
    json latency = nullptr;
    if (total != r.tick_ms.end() && tick < total->second.size())
      latency = rounded(total->second[tick], 1e-4);
    const double length = p.path.empty() ? 0.0 : p.path.back().s - p.path.front().s;
    plans.push_back({{"index", i},
                     {"t", p.t},
                     {"tick", tick},
                     {"action", p.action},
                     {"trigger", p.trigger},
                     {"tick_ms", latency},
                     {"repair_ms", p.repair_ms ? json(rounded(*p.repair_ms, 1e-4)) : json()},
                     {"expansions", p.expansions ? json(*p.expansions) : json()},
                     {"length_m", rounded(length, 1e-3)},
                     {"samples", p.path.size()},
                     {"path", pathJson(p.path)}});
  }
  json failure = nullptr;
  if (r.failure)
    failure = {{"outcome", sim::toString(r.failure->outcome)},
               {"x", r.failure->where.x()},
               {"y", r.failure->where.y()},
               {"detail", r.failure->detail}};
  return {{"start", poseJson(r.start)},
          {"goal", poseJson(r.goal)},
          {"outcome", sim::toString(r.outcome)},
          {"reason", r.reason},
          {"failure", failure},
          {"repairs", r.repairs},
          {"reseeds", r.reseeds},
          {"plans", plans}};
}

json ticksJson(const sim::RunResult& r, double rate_hz) {
  const auto total = r.tick_ms.find("total");
  const std::size_t ticks = total == r.tick_ms.end() ? 0 : total->second.size();
  json per_tick = json::object(), per_call = json::object();
  for (const auto& [module, samples] : r.tick_ms)
    (samples.size() == ticks ? per_tick : per_call)[module] = roundedArray(samples, 1e-4);
  return {{"rate_hz", rate_hz},
          {"ticks", ticks},
          {"unit", "ms"},
          {"per_tick", per_tick},
          {"per_call", per_call}};
}

}  // namespace tp::viewer
