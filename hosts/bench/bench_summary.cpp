#include "bench_summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>

#include "sample_stats.hpp"

namespace tp::bench {

using nlohmann::json;

Moments moments(const std::vector<double>& v) {
  Moments m;
  m.n = v.size();
  if (v.empty()) return m;
  m.mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  double ss = 0;
  for (double x : v) ss += (x - m.mean) * (x - m.mean);
  m.sd = v.size() > 1 ? std::sqrt(ss / double(v.size() - 1)) : 0.0;
  return m;
}

namespace {

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json momentsJson(const std::vector<double>& v) {
  const Moments m = moments(v);
  return m.n ? json{{"mean", m.mean}, {"sd", m.sd}, {"n", m.n}}
             : json{{"mean", nullptr}, {"sd", nullptr}, {"n", 0}};
}

using TrialOf = std::tuple<int, int, std::string>;  // map, pair, variant

// The oracle's verdict per trial of the protocol, from whichever row has one.
std::map<TrialOf, bool> verdicts(const std::vector<TrialRow>& rows,
                                 const std::map<std::string, std::string>& variant_of) {
  std::map<TrialOf, bool> v;
  for (const TrialRow& r : rows)
    if (auto it = variant_of.find(r.planner); r.feasible && it != variant_of.end())
      v.emplace(TrialOf{r.map, r.pair, it->second}, *r.feasible);
  return v;
}

json summaryOf(const RowMeta& row, const std::vector<const TrialRow*>& rows,
               const std::map<TrialOf, bool>& verdict) {
  std::vector<double> length, cpu, repair, ratio;
  std::map<std::string, double> tick_sum;
  std::size_t ticks = 0, successes = 0, feasible = 0, feasible_successes = 0;
  int repairs = 0, reseeds = 0;
  json failures = json::object();
  for (const TrialRow* r : rows) {
    const auto v = r->feasible ? r->feasible : [&]() -> std::optional<bool> {
      auto it = verdict.find({r->map, r->pair, row.variant});
      return it == verdict.end() ? std::nullopt : std::optional<bool>(it->second);
    }();
    if (v && *v) ++feasible;
    if (r->success()) {
      ++successes;
      if (v && *v) ++feasible_successes;
      length.push_back(r->path_length_m);
      if (auto c = r->costRatio()) ratio.push_back(*c);
    } else {
      failures[r->outcome] = failures.value(r->outcome, 0) + 1;
    }
    if (!r->ran()) continue;
    cpu.push_back(r->planning_cpu_ms);
    repair.insert(repair.end(), r->repair_ms.begin(), r->repair_ms.end());
    for (const auto& [module, ms] : r->tick_sum_ms) tick_sum[module] += ms;
    ticks += r->ticks - 1;  // the seed's tick is not a control tick of Table III
    repairs += r->repairs;
    reseeds += r->reseeds;
  }
  json tick = json::object();
  for (const auto& [module, ms] : tick_sum) tick[module] = ticks ? ms / double(ticks) : 0.0;
  const double n = double(rows.size());
  return {{"name", row.name},
          {"label", row.label},
          {"planner", row.planner},
          {"variant", row.variant},
          {"trials", rows.size()},
          {"successes", successes},
          {"success_pct", rows.empty() ? json(nullptr) : json(100.0 * double(successes) / n)},
          {"feasible_trials", feasible},
          {"success_feasible_pct",
           feasible ? json(100.0 * double(feasible_successes) / double(feasible)) : json(nullptr)},
          {"path_length_m", momentsJson(length)},
          {"cpu_ms", momentsJson(cpu)},
          {"repair_ms",
           {{"p50", number(hosts::nearestRank(repair, 0.5))},
            {"p99", number(hosts::nearestRank(repair, 0.99))},
            {"n", repair.size()}}},
          {"cost_ratio",
           {{"mean", ratio.empty() ? json(nullptr) : json(moments(ratio).mean)},
            {"p95", number(hosts::nearestRank(ratio, 0.95))},
            {"n", ratio.size()}}},
          {"failures", failures},
          {"repairs", repairs},
          {"reseeds", reseeds},
          {"ticks", ticks},
          {"tick_ms", tick},
          {"paper", toJson(row.paper)}};
}

}  // namespace

json plannerSummaries(const BenchMeta& meta, const std::vector<TrialRow>& rows) {
  std::map<std::string, std::string> variant_of;
  for (const RowMeta& r : meta.rows) variant_of[r.name] = r.variant;
  const auto verdict = verdicts(rows, variant_of);
  json out = json::array();
  for (const RowMeta& row : meta.rows) {
    std::vector<const TrialRow*> mine;
    for (const TrialRow& r : rows)
      if (r.planner == row.name) mine.push_back(&r);
    out.push_back(summaryOf(row, mine, verdict));
  }
  return out;
}

json benchSummary(const BenchMeta& meta, const RunInfo& run, const std::vector<TrialRow>& rows) {
  json j = {{"format", "terrainplanner-bench"}, {"version", 1}};
  const json m = toJson(meta);
  for (const auto& [k, v] : m.items()) j[k] = v;
  j["trials"] = rows.size();
  j["run"] = toJson(run);
  j["planners"] = plannerSummaries(meta, rows);
  return j;
}

const std::vector<std::string>& runSpecificSummaryFields() {
  static const std::vector<std::string> f{"run", "cpu_ms", "repair_ms", "tick_ms"};
  return f;
}

json withoutRunSpecific(json j, const std::vector<std::string>& fields) {
  if (j.is_object()) {
    for (const std::string& f : fields) j.erase(f);
    for (auto& [k, v] : j.items()) v = withoutRunSpecific(v, fields);
  } else if (j.is_array()) {
    for (auto& v : j) v = withoutRunSpecific(v, fields);
  }
  return j;
}

}  // namespace tp::bench
