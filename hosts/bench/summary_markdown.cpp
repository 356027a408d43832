#include "summary_markdown.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <vector>

namespace tp::bench {

using nlohmann::json;

const std::vector<PaperTickModule>& paperTableIII() {
  // hybrid-terrain-aware-planning.tex, Table III.
  static const std::vector<PaperTickModule> t{
      {"Cost-map fusion (soil + slope)", 1.17}, {"Edge collision checks", 0.94},
      {"D* Lite vertex expansions", 0.61},      {"Dubins / bicycle integration", 0.28},
      {"Bekker-cost evaluation", 0.25},         {"Total", 3.25}};
  return t;
}

namespace {

std::string fixed(const json& v, int digits = 1) {
  if (!v.is_number()) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v.get<double>());
  return buf;
}

std::string meanSd(const json& m, int digits = 1) {
  if (!m.is_object() || !m.value("mean", json()).is_number()) return "–";
  return fixed(m["mean"], digits) + " ± " + fixed(m["sd"], digits);
}

std::string paperCell(const json& paper, const char* key, int digits = 1) {
  if (!paper.contains(key)) return "–";
  return paper[key].is_object() ? meanSd(paper[key], digits) : fixed(paper[key], digits);
}

std::string failures(const json& f) {
  std::string s;
  for (const auto& [k, v] : f.items()) s += (s.empty() ? "" : ", ") + k + " " + v.dump();
  return s.empty() ? "none" : s;
}

void header(std::ostringstream& o, const json& s) {
  const json& run = s["run"];
  const json& m = run["machine"];
  o << "# Benchmark `" << s["name"].get<std::string>() << "`\n\n"
    << s["trials"] << " trials of " << s["total_trials"] << " (" << s["maps"].size() << " maps × "
    << s["pairs_per_map"] << " pairs × " << s["rows"].size() << " planner rows); shard "
    << s["shard"]["index"] << "/" << s["shard"]["count"] << "; config hash `"
    << s["config_hash"].get<std::string>() << "`; commit `" << s["commit"].get<std::string>()
    << "`.\n\n"
    << "Run " << run.value("date", "") << " on " << m.value("hostname", "?") << " ("
    << m.value("cpu", "?") << ", " << m.value("cores", 0) << " cores), --jobs "
    << run.value("jobs", 1) << ", wall " << fixed(run.value("wall_time_s", 0.0)) << " s.\n\n";
}

void tableII(std::ostringstream& o, const json& planners) {
  o << "## Table II: closed-loop results, ours beside the paper's\n\n"
    << "| Planner | Trials | Success [%] | paper | Success, feasible [%] | Path [m] | paper "
       "| CPU [ms] | paper | Repair p50 / p99 [ms] | Cost / oracle mean (p95) | Failures |\n"
    << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const json& p : planners) {
    const json& paper = p["paper"];
    o << "| " << p["label"].get<std::string>() << " | " << p["trials"] << " | "
      << fixed(p["success_pct"]) << " | " << paperCell(paper, "success_pct") << " | "
      << fixed(p["success_feasible_pct"]) << " (" << p["feasible_trials"] << ") | "
      << meanSd(p["path_length_m"]) << " | " << paperCell(paper, "path_length_m") << " | "
      << meanSd(p["cpu_ms"]) << " | " << paperCell(paper, "cpu_ms") << " | "
      << fixed(p["repair_ms"]["p50"], 2) << " / " << fixed(p["repair_ms"]["p99"], 2) << " | "
      << fixed(p["cost_ratio"]["mean"], 3) << " (" << fixed(p["cost_ratio"]["p95"], 3) << ") | "
      << failures(p["failures"]) << " |\n";
  }
  o << "\nPaper: Table II of the paper (50 Perlin maps, 1000 runs, mean ± SD). Ours: path "
       "length over the successful trials; planning CPU per trial (seed, repairs, re-seeds, "
       "triggers, planner map updates) over the trials that ran; repair latency over every "
       "tick a repair ran; success among feasible = successes / trials the oracle found "
       "feasible (their count in brackets); cost / oracle = J of the driven path on the true "
       "map over the oracle's lattice optimum, successes only.\n\n";
}

double tickMs(const json& p, const std::vector<const char*>& modules) {
  double sum = 0;
  for (const char* m : modules) sum += p["tick_ms"].value(m, 0.0);
  return sum;
}

void tableIII(std::ostringstream& o, const json& planners) {
  struct Line {
    std::string name, paper;
    std::vector<const char*> modules;
  };
  const auto& t = paperTableIII();
  auto ms = [](double v) { return fixed(v, 2); };
  const std::vector<Line> lines{
      {"Cost-map fusion incl. Bekker (`fusion`)", ms(t[0].ms) + " + " + ms(t[4].ms), {"fusion"}},
      {"Collision checks + primitive integration (`trigger`)",
       ms(t[1].ms) + " + " + ms(t[3].ms),
       {"trigger"}},
      {"D* Lite expansions (`repair`)", ms(t[2].ms), {"repair"}},
      {"Planner map updates (`planner_update`)", "–", {"planner_update"}},
      {"Re-seeds (`reseed`)", "–", {"reseed"}},
      {"Seed and first repair (`seed`, `prime`)", "–", {"seed", "prime"}},
      {"**Total**, the planner's tick (`total`)", ms(t[5].ms), {"total"}},
      {"Host: LiDAR emulation (`lidar`)", "–", {"lidar"}},
      {"Host: mapping (`mapping`)", "–", {"mapping"}},
  };
  o << "## Table III: runtime per 100 Hz tick, mean over the control ticks after the seed "
       "[ms]\n\n| Module | paper |";
  for (const json& p : planners) o << " " << p["label"].get<std::string>() << " |";
  o << "\n|---|---:|";
  for (std::size_t i = 0; i < planners.size(); ++i) o << "---:|";
  o << "\n";
  for (const Line& l : lines) {
    o << "| " << l.name << " | " << l.paper << " |";
    for (const json& p : planners) o << " " << ms(tickMs(p, l.modules)) << " |";
    o << "\n";
  }
  o << "\nThe paper times Bekker evaluation apart (0.25 ms); here it is inside `fusion`, and "
       "collision checks and Dubins integration are both the `trigger` module (re-checking the "
       "committed path). The seed's own tick is left out (it is in the planning CPU of Table "
       "II). Ticks per planner: ";
  for (std::size_t i = 0; i < planners.size(); ++i)
    o << (i ? ", " : "") << planners[i]["name"].get<std::string>() << " " << planners[i]["ticks"];
  o << ".\n\n";
}

void sweepTable(std::ostringstream& o, const json& s) {
  if (s["sweep"].get<std::string>().empty()) return;
  o << "## Sweep `" << s["sweep"].get<std::string>() << "`\n\n"
    << "| Variant | Planner | Success [%] | Success, feasible [%] | Path [m] | CPU [ms] | "
       "Cost / oracle mean (p95) | Repair p99 [ms] |\n|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (const json& p : s["planners"])
    o << "| " << p["variant"].get<std::string>() << " | " << p["planner"].get<std::string>()
      << " | " << fixed(p["success_pct"]) << " | " << fixed(p["success_feasible_pct"]) << " | "
      << meanSd(p["path_length_m"]) << " | " << meanSd(p["cpu_ms"]) << " | "
      << fixed(p["cost_ratio"]["mean"], 3) << " (" << fixed(p["cost_ratio"]["p95"], 3) << ") | "
      << fixed(p["repair_ms"]["p99"], 2) << " |\n";
  o << "\n";
}

void failureTable(std::ostringstream& o, const json& planners) {
  std::set<std::string> kinds;
  for (const json& p : planners)
    for (const auto& [k, v] : p["failures"].items()) kinds.insert(k);
  o << "## Failures by outcome\n\n";
  if (kinds.empty()) {
    o << "None.\n\n";
    return;
  }
  o << "| Planner |";
  for (const auto& k : kinds) o << " " << k << " |";
  o << "\n|---|";
  for (std::size_t i = 0; i < kinds.size(); ++i) o << "---:|";
  o << "\n";
  for (const json& p : planners) {
    o << "| " << p["label"].get<std::string>() << " |";
    for (const auto& k : kinds) o << " " << p["failures"].value(k, 0) << " |";
    o << "\n";
  }
  o << "\nThe reason of every failure is in trials.csv (`failure_reason`).\n\n";
}

}  // namespace

std::string summaryMarkdown(const json& s) {
  std::ostringstream o;
  header(o, s);
  tableII(o, s["planners"]);
  tableIII(o, s["planners"]);
  sweepTable(o, s);
  failureTable(o, s["planners"]);
  o << "## Plots\n\n![success](success.png)\n\n![planning CPU](cpu.png)\n\n"
       "![cost ratio](cost_ratio.png)\n";
  return o.str();
}

}  // namespace tp::bench
