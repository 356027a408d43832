#include "bench_meta.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <ctime>
#include <fstream>
#include <thread>

namespace tp::bench {

using nlohmann::json;

BenchMeta BenchMeta::of(const BenchConfig& c, const std::string& commit, const Shard& shard) {
  BenchMeta m;
  m.name = c.name;
  m.config_hash = c.hash;
  m.commit = commit;
  m.sweep = c.sweep;
  m.variants = c.variants;
  for (const RowSpec& r : c.rows)
    m.rows.push_back({r.name, r.label, r.planner, r.variant, r.paper});
  m.maps = drawMaps(c.maps);
  m.pairs_per_map = c.pairs.per_map;
  m.total_trials = c.trialCount();
  m.trial_time_limit_s = c.trial.time_limit_s;
  m.shard = shard;
  return m;
}

json toJson(const PaperNumbers& p) {
  json j = json::object();
  if (p.success_pct) j["success_pct"] = *p.success_pct;
  if (p.path_length_m)
    j["path_length_m"] = {{"mean", (*p.path_length_m)[0]}, {"sd", (*p.path_length_m)[1]}};
  if (p.cpu_ms) j["cpu_ms"] = {{"mean", (*p.cpu_ms)[0]}, {"sd", (*p.cpu_ms)[1]}};
  return j;
}

namespace {

PaperNumbers paperFrom(const json& j) {
  PaperNumbers p;
  if (j.contains("success_pct")) p.success_pct = j["success_pct"].get<double>();
  auto pair = [&](const char* k) {
    return std::vector<double>{j[k]["mean"].get<double>(), j[k]["sd"].get<double>()};
  };
  if (j.contains("path_length_m")) p.path_length_m = pair("path_length_m");
  if (j.contains("cpu_ms")) p.cpu_ms = pair("cpu_ms");
  return p;
}

}  // namespace

json toJson(const BenchMeta& m) {
  json rows = json::array(), maps = json::array();
  for (const RowMeta& r : m.rows)
    rows.push_back({{"name", r.name},
                    {"label", r.label},
                    {"planner", r.planner},
                    {"variant", r.variant},
                    {"paper", toJson(r.paper)}});
  for (const MapDraw& d : m.maps)
    maps.push_back(
        {{"index", d.index}, {"seed", d.seed}, {"obstacle_density", d.obstacle_density}});
  return {{"name", m.name},
          {"config_hash", m.config_hash},
          {"commit", m.commit},
          {"sweep", m.sweep},
          {"variants", m.variants},
          {"rows", rows},
          {"maps", maps},
          {"pairs_per_map", m.pairs_per_map},
          {"total_trials", m.total_trials},
          {"trial_time_limit_s", m.trial_time_limit_s},
          {"shard", {{"index", m.shard.index}, {"count", m.shard.count}}}};
}

BenchMeta metaFromJson(const json& j) {
  BenchMeta m;
  m.name = j.at("name").get<std::string>();
  m.config_hash = j.at("config_hash").get<std::string>();
  m.commit = j.at("commit").get<std::string>();
  m.sweep = j.at("sweep").get<std::string>();
  m.variants = j.at("variants").get<std::vector<std::string>>();
  for (const json& r : j.at("rows"))
    m.rows.push_back({r.at("name").get<std::string>(), r.at("label").get<std::string>(),
                      r.at("planner").get<std::string>(), r.at("variant").get<std::string>(),
                      paperFrom(r.at("paper"))});
  for (const json& d : j.at("maps"))
    m.maps.push_back({d.at("index").get<int>(), d.at("seed").get<std::uint64_t>(),
                      d.at("obstacle_density").get<double>()});
  m.pairs_per_map = j.at("pairs_per_map").get<int>();
  m.total_trials = j.at("total_trials").get<std::size_t>();
  m.trial_time_limit_s = j.at("trial_time_limit_s").get<double>();
  m.shard = {j.at("shard").at("index").get<int>(), j.at("shard").at("count").get<int>()};
  return m;
}

json toJson(const RunInfo& r) {
  return {{"config_file", r.config_file}, {"date", r.date},
          {"wall_time_s", r.wall_time_s}, {"jobs", r.jobs},
          {"machine", r.machine},         {"merged_from", r.merged_from}};
}

RunInfo runFromJson(const json& j) {
  RunInfo r;
  r.config_file = j.value("config_file", "");
  r.date = j.value("date", "");
  r.wall_time_s = j.value("wall_time_s", 0.0);
  r.jobs = j.value("jobs", 1);
  r.machine = j.value("machine", json::object());
  r.merged_from = j.value("merged_from", std::vector<std::string>{});
  return r;
}

json machineInfo() {
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  std::string cpu;
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  struct utsname u {};
  uname(&u);
  return {{"hostname", host},
          {"cpu", cpu},
          {"cores", std::thread::hardware_concurrency()},
          {"os", std::string(u.sysname) + " " + u.release + " " + u.machine}};
}

std::string isoDateUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace tp::bench
