#include "ompl_log.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "synthetic_rows.hpp"

namespace tp::bench {
namespace {

using ::testing::ElementsAre;

// An independent reader of the format ompl_benchmark_statistics.py parses (OMPL 1.5's
// Benchmark::saveResultsToStream): it follows the script's reading order and fails the test on
// anything the script would choke on.
struct OmplLog {
  std::string library, version, experiment, host, date, setup, cpu, enum_line;
  std::map<std::string, std::string> experiment_properties;
  long seed = -1, runs_per_planner = -1;
  double time_limit = -1, memory_limit = -1, total_time = -1;
  struct Planner {
    std::string name;
    std::vector<std::string> common, property_names, property_types;
    std::vector<std::vector<std::string>> runs;
  };
  std::vector<Planner> planners;
};

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> t;
  for (std::string w; in >> w;) t.push_back(w);
  return t;
}

OmplLog parse(const std::string& text) {
  std::istringstream in(text);
  auto line = [&] {
    std::string l;
    if (!std::getline(in, l)) ADD_FAILURE() << "the log ends early";
    return l;
  };
  auto block = [&] {
    EXPECT_EQ(line(), "<<<|");
    std::string v;
    for (std::string l = line(); l.rfind("|>>>", 0) != 0; l = line()) v += l + "\n";
    return v;
  };
  auto counted = [&](const std::string& l, const std::string& tail) {
    const auto t = tokens(l);
    EXPECT_GE(t.size(), 2u) << l;
    EXPECT_EQ(l.substr(l.find(' ') + 1), tail) << l;
    return std::stol(t.at(0));
  };
  OmplLog log;
  auto t = tokens(line());
  EXPECT_EQ(t.size(), 3u);
  EXPECT_EQ(t.at(1), "version");
  log.library = t.at(0), log.version = t.at(2);
  t = tokens(line());
  EXPECT_EQ(t.at(0), "Experiment");
  log.experiment = t.back();
  const long props = counted(line(), "experiment properties");
  for (long i = 0; i < props; ++i) {
    const std::string l = line();
    const auto eq = l.find(" = ");
    EXPECT_NE(eq, std::string::npos) << l;
    const auto name_type = tokens(l.substr(0, eq));
    EXPECT_GE(name_type.size(), 2u) << l;
    log.experiment_properties[name_type.front()] = l.substr(eq + 3);
  }
  t = tokens(line());
  EXPECT_EQ(t.at(0), "Running");
  log.host = t.back();
  const std::string starting = line();
  EXPECT_EQ(starting.rfind("Starting at ", 0), 0u);
  log.date = starting.substr(12);
  log.setup = block();
  log.cpu = block();
  log.seed = counted(line(), "is the random seed");
  std::string l = line();
  log.time_limit = std::stod(tokens(l).at(0));
  EXPECT_EQ(l.substr(l.find(' ') + 1), "seconds per run");
  l = line();
  log.memory_limit = std::stod(tokens(l).at(0));
  EXPECT_EQ(l.substr(l.find(' ') + 1), "MB per run");
  log.runs_per_planner = counted(line(), "runs per planner");
  l = line();
  log.total_time = std::stod(tokens(l).at(0));
  EXPECT_EQ(l.substr(l.find(' ') + 1), "seconds spent to collect the data");
  EXPECT_EQ(counted(line(), "enum type"), 1);
  log.enum_line = line();
  const long planners = counted(line(), "planners");
  static const std::regex type("REAL|INTEGER|BOOLEAN|ENUM|TEXT|VARCHAR\\([0-9]+\\)");
  for (long p = 0; p < planners; ++p) {
    OmplLog::Planner pl;
    pl.name = line();
    const long common = std::stol(tokens(line()).at(0));
    for (long i = 0; i < common; ++i) pl.common.push_back(line());
    const long n = counted(line(), "properties for each run");
    for (long i = 0; i < n; ++i) {
      const auto f = tokens(line());
      EXPECT_TRUE(std::regex_match(f.back(), type)) << f.back();
      std::string name;
      for (std::size_t k = 0; k + 1 < f.size(); ++k) name += (k ? "_" : "") + f[k];
      pl.property_names.push_back(name);
      pl.property_types.push_back(f.back());
    }
    const long runs = counted(line(), "runs");
    for (long r = 0; r < runs; ++r) {
      const std::string values = line();
      EXPECT_EQ(values.substr(values.size() - 2), "; ") << "a run line ends with '; '";
      std::vector<std::string> v;
      for (std::size_t a = 0, b; (b = values.find("; ", a)) != std::string::npos; a = b + 2)
        v.push_back(values.substr(a, b - a));
      EXPECT_EQ(v.size(), std::size_t(n)) << values;
      pl.runs.push_back(v);
    }
    EXPECT_EQ(line(), ".");
    log.planners.push_back(pl);
  }
  std::string rest;
  EXPECT_FALSE(std::getline(in, rest)) << "after the last planner: " << rest;
  return log;
}

TEST(OmplLog, ParsesAsTheStatisticsScriptReadsIt) {
  const BenchMeta meta = test::syntheticMeta();
  RunInfo run;
  run.date = "2026-01-02T03:04:05Z";
  run.wall_time_s = 12.5;
  run.machine = {{"hostname", "node7"}, {"cpu", "Test CPU"}, {"cores", 2}, {"os", "Linux"}};
  std::ostringstream out;
  writeOmplLog(out, meta, run, test::syntheticRows());
  const OmplLog log = parse(out.str());
  EXPECT_EQ(log.library, "TerrainPlanner");
  EXPECT_EQ(log.experiment, "synthetic");
  EXPECT_EQ(log.experiment_properties.at("config_hash"), "0123456789abcdef");
  EXPECT_EQ(log.experiment_properties.at("git_commit"), "abc");
  // The script turns property names into SQLite columns (ALTER TABLE ... ADD name TYPE).
  static const std::set<std::string> keywords{"commit", "order",   "group", "select", "table",
                                              "index",  "default", "check", "key",    "values"};
  for (const auto& [name, value] : log.experiment_properties)
    EXPECT_FALSE(keywords.count(name)) << name;
  EXPECT_EQ(log.experiment_properties.at("shard"), "0/1");
  EXPECT_EQ(log.host, "node7");
  EXPECT_EQ(log.date, "2026-01-02T03:04:05Z");
  EXPECT_EQ(log.seed, 5);
  EXPECT_EQ(log.time_limit, 60);
  EXPECT_EQ(log.runs_per_planner, 3);
  EXPECT_EQ(log.total_time, 12.5);
  EXPECT_EQ(log.enum_line,
            "status|success|collision|attitude|immobilized|timeout|planner_failed|crash");
  ASSERT_EQ(log.planners.size(), 2u);
  const auto& a = log.planners[0];
  EXPECT_EQ(a.name, "a");
  EXPECT_THAT(a.common, ElementsAre("label = Planner A", "variant = "));
  // OMPL writes the property names sorted; these are the columns Planner Arena shows.
  EXPECT_TRUE(std::is_sorted(a.property_names.begin(), a.property_names.end()));
  for (const std::string& name : a.property_names) EXPECT_FALSE(keywords.count(name)) << name;
  auto column = [&](const std::string& name) {
    const auto it = std::find(a.property_names.begin(), a.property_names.end(), name);
    EXPECT_NE(it, a.property_names.end()) << name;
    return std::size_t(it - a.property_names.begin());
  };
  const std::size_t time = column("time"), solved = column("solved"),
                    length = column("solution_length"), status = column("status"),
                    ratio = column("cost_ratio");
  EXPECT_EQ(a.property_types[time], "REAL");
  EXPECT_EQ(a.property_types[status], "ENUM");
  ASSERT_EQ(a.runs.size(), 3u);
  EXPECT_EQ(std::stod(a.runs[0][time]), 0.002);  // 2 ms of planning CPU
  EXPECT_EQ(a.runs[0][solved], "1");
  EXPECT_EQ(std::stod(a.runs[0][length]), 10.0);
  EXPECT_EQ(std::stod(a.runs[0][ratio]), 1.2);
  EXPECT_EQ(a.runs[1][status], "1");  // collision
  EXPECT_EQ(a.runs[1][ratio], "");    // unknown: the script stores NULL
  EXPECT_EQ(a.runs[2][status], "6");  // crash
  EXPECT_EQ(a.runs[2][time], "");     // the crashed worker measured nothing
}

}  // namespace
}  // namespace tp::bench
