#include "ompl_log.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "exact_number.hpp"

namespace tp::bench {

using hosts::exactNumber;

namespace {

// OMPL's benchmark log reads an empty field as "no value".
std::string finiteOrEmpty(double d) { return std::isfinite(d) ? exactNumber(d) : ""; }

std::string finiteOrEmpty(const std::optional<double>& d) { return d ? finiteOrEmpty(*d) : ""; }

int statusIndex(const std::string& outcome) {
  const auto& v = omplStatusValues();
  return int(std::find(v.begin(), v.end(), outcome) - v.begin());
}

using Property = std::pair<std::string, std::function<std::string(const TrialRow&)>>;

// Sorted by name, as OMPL writes them.
std::vector<Property> runProperties() {
  std::vector<Property> p{
      {"time REAL",
       [](const TrialRow& r) { return r.ran() ? finiteOrEmpty(r.planning_cpu_ms / 1e3) : ""; }},
      {"solved BOOLEAN", [](const TrialRow& r) { return std::string(r.success() ? "1" : "0"); }},
      {"solution length REAL",
       [](const TrialRow& r) { return r.ran() ? finiteOrEmpty(r.path_length_m) : ""; }},
      {"status ENUM", [](const TrialRow& r) { return std::to_string(statusIndex(r.outcome)); }},
      {"path cost REAL", [](const TrialRow& r) { return finiteOrEmpty(r.path_cost); }},
      {"oracle cost REAL", [](const TrialRow& r) { return finiteOrEmpty(r.oracle_cost); }},
      {"cost ratio REAL", [](const TrialRow& r) { return finiteOrEmpty(r.costRatio()); }},
      {"feasible BOOLEAN",
       [](const TrialRow& r) { return r.feasible ? std::string(*r.feasible ? "1" : "0") : ""; }},
      {"repairs INTEGER", [](const TrialRow& r) { return std::to_string(r.repairs); }},
      {"reseeds INTEGER", [](const TrialRow& r) { return std::to_string(r.reseeds); }},
      {"tick p99 REAL",
       [](const TrialRow& r) { return r.ran() ? finiteOrEmpty(r.tick_p99_ms) : ""; }},
      {"sim time REAL", [](const TrialRow& r) { return finiteOrEmpty(r.sim_time_s); }},
      {"wall time REAL", [](const TrialRow& r) { return finiteOrEmpty(r.wall_time_s); }},
      {"map INTEGER", [](const TrialRow& r) { return std::to_string(r.map); }},
      {"map seed INTEGER", [](const TrialRow& r) { return std::to_string(r.map_seed); }},
      {"pair INTEGER", [](const TrialRow& r) { return std::to_string(r.pair); }},
      {"trial INTEGER", [](const TrialRow& r) { return std::to_string(r.trial); }},
  };
  std::sort(p.begin(), p.end(),
            [](const Property& a, const Property& b) { return a.first < b.first; });
  return p;
}

// One line of text per value: the log is line-oriented.
std::string oneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

}  // namespace

const std::vector<std::string>& omplStatusValues() {
  static const std::vector<std::string> v{"success", "collision",      "attitude", "immobilized",
                                          "timeout", "planner_failed", "crash"};
  return v;
}

void writeOmplLog(std::ostream& out, const BenchMeta& meta, const RunInfo& run,
                  const std::vector<TrialRow>& rows) {
  std::map<std::string, std::vector<const TrialRow*>> of;
  for (const TrialRow& r : rows) of[r.planner].push_back(&r);
  std::size_t per_planner = 0;
  for (const auto& [name, list] : of) per_planner = std::max(per_planner, list.size());
  out << "TerrainPlanner version 0.1.0\n"
      << "Experiment " << (meta.name.empty() ? "NO_NAME" : meta.name) << "\n"
      << "5 experiment properties\n"
      << "config_hash VARCHAR(16) = " << meta.config_hash << "\n"
      << "git_commit VARCHAR(64) = " << meta.commit << "\n"
      << "maps INTEGER = " << meta.maps.size() << "\n"
      << "pairs_per_map INTEGER = " << meta.pairs_per_map << "\n"
      << "shard VARCHAR(16) = " << meta.shard.str() << "\n"
      << "Running on " << oneLine(run.machine.value("hostname", "UNKNOWN")) << "\n"
      << "Starting at " << run.date << "\n"
      << "<<<|\nTerrainPlanner closed-loop benchmark '" << meta.name << "': " << meta.total_trials
      << " trials; rows:\n";
  for (const RowMeta& r : meta.rows) out << "  " << r.name << ": " << oneLine(r.label) << "\n";
  out << "|>>>\n<<<|\n"
      << oneLine(run.machine.value("cpu", "")) << ", " << run.machine.value("cores", 0)
      << " cores, " << oneLine(run.machine.value("os", "")) << "\n|>>>\n"
      << (meta.maps.empty() ? 0 : meta.maps.front().seed) << " is the random seed\n"
      << meta.trial_time_limit_s << " seconds per run\n"
      << "0 MB per run\n"
      << per_planner << " runs per planner\n"
      << run.wall_time_s << " seconds spent to collect the data\n"
      << "1 enum type\nstatus";
  for (const std::string& s : omplStatusValues()) out << "|" << s;
  out << "\n" << meta.rows.size() << " planners\n";
  const auto props = runProperties();
  for (const RowMeta& r : meta.rows) {
    const auto& list = of[r.name];
    out << r.name << "\n2 common properties\nlabel = " << oneLine(r.label)
        << "\nvariant = " << r.variant << "\n"
        << props.size() << " properties for each run\n";
    for (const auto& [name, value] : props) out << name << "\n";
    out << list.size() << " runs\n";
    for (const TrialRow* row : list) {
      for (const auto& [name, value] : props) out << value(*row) << "; ";
      out << "\n";
    }
    out << ".\n";
  }
}

}  // namespace tp::bench
