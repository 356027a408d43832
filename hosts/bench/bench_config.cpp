#include "bench_config.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <set>

#include "config_hash.hpp"
#include "config_overrides.hpp"
#include "sim_settings.hpp"
#include "tp/config/schema_validation.hpp"
#include "tp/config/yaml_source.hpp"
#include "tp/io/map_source.hpp"
#include "tp/params/exact_integer.hpp"

namespace tp::bench {

namespace fs = std::filesystem;

namespace {

std::string positionOf(const ParamValues& v, const std::string& key) {
  const std::string s = v.where(key).str();
  return s.empty() ? "" : s + ": ";
}

}  // namespace

const ParamSchema& MapsSpec::schema() {
  static const ParamSchema s{
      integerParam("count", 50, 1, 1e6, "number of maps"),
      integerParam("seed", 1, 0, kMaxExactInteger - 1e6, "map i is generated from seed + i"),
      integerParam("cells_x", 1024, 8, 32768, "map width in cells (east)"),
      integerParam("cells_y", 1024, 8, 32768, "map height in cells (north)"),
      numberParam("resolution_m", 0.1, "m", 1e-3, 1e3, "cell size"),
      numberListParam("obstacle_density", std::vector<double>{0.02, 0.06}, "1", 2, 0.0, 0.5,
                      "[min, max]: each map's obstacle density is drawn uniformly in it"),
  };
  return s;
}

MapsSpec MapsSpec::fromParams(const ParamValues& v) {
  MapsSpec m;
  m.count = int(v.integer("count"));
  m.seed = std::uint64_t(v.integer("seed"));
  m.cells_x = int(v.integer("cells_x"));
  m.cells_y = int(v.integer("cells_y"));
  m.resolution_m = v.number("resolution_m");
  m.density_min = v.numberList("obstacle_density")[0];
  m.density_max = v.numberList("obstacle_density")[1];
  if (m.density_min > m.density_max)
    throw InputError(positionOf(v, "obstacle_density") +
                     "maps.obstacle_density: [min, max] with min <= max, in [0, 0.5] (1)");
  if (std::int64_t(m.cells_x) * m.cells_y > kMaxMapCells)
    throw InputError(positionOf(v, "cells_x") + "maps.cells_x * maps.cells_y = " +
                     std::to_string(std::int64_t(m.cells_x) * m.cells_y) +
                     " cells is beyond the limit; allowed [1, " + std::to_string(kMaxMapCells) +
                     "] cells (a map's planning layers take ~40 bytes a cell)");
  return m;
}

const ParamSchema& PairsSpec::schema() {
  static const ParamSchema s{
      integerParam("per_map", 20, 1, 1e6, "start-goal pairs per map"),
      numberParam("min_distance_m", 75, "m", 0.0, 1e5, "least straight-line start-goal distance"),
      numberParam("max_distance_m", 100, "m", 0.0, 1e5, "largest straight-line distance"),
      numberParam("margin_m", 5, "m", 0.0, 1e4, "start and goal keep this far from the map edge"),
      integerParam("max_attempts", 100000, 1, 1e9,
                   "draws per map before the bench gives up placing its pairs"),
  };
  return s;
}

PairsSpec PairsSpec::fromParams(const ParamValues& v) {
  PairsSpec p;
  p.per_map = int(v.integer("per_map"));
  p.min_distance_m = v.number("min_distance_m");
  p.max_distance_m = v.number("max_distance_m");
  p.margin_m = v.number("margin_m");
  p.max_attempts = int(v.integer("max_attempts"));
  if (p.min_distance_m > p.max_distance_m)
    throw InputError(positionOf(v, "max_distance_m") + "pairs.max_distance_m: must be >= " +
                     "min_distance_m (" + std::to_string(p.min_distance_m) + " m)");
  return p;
}

const ParamSchema& TrialLimits::schema() {
  static const ParamSchema s{
      numberParam("time_limit_s", 600, "s", 1e-3, 86400,
                  "wall-clock limit of one trial's worker process; past it the worker is "
                  "killed and the trial recorded as `timeout`"),
  };
  return s;
}

TrialLimits TrialLimits::fromParams(const ParamValues& v) { return {v.number("time_limit_s")}; }

const ParamSchema& OutputSpec::schema() {
  static const ParamSchema s{
      stringParam("runs", std::string("all"),
                  "trials that keep runs/<trial>/summary.json and trajectory.csv",
                  {"all", "failures", "none"}),
  };
  return s;
}

OutputSpec OutputSpec::fromParams(const ParamValues& v) { return {v.string("runs")}; }

const ParamSchema& PaperNumbers::schema() {
  static const ParamSchema s{
      numberParam("success_pct", 0.0, "%", 0.0, 100.0, "the paper's success rate"),
      numberListParam("path_length_m", std::vector<double>{}, "m", 2, 0.0, 1e6,
                      "the paper's path length [mean, sd]"),
      numberListParam("cpu_ms", std::vector<double>{}, "ms", 2, 0.0, 1e9,
                      "the paper's planning CPU per trial [mean, sd]"),
  };
  return s;
}

PaperNumbers PaperNumbers::fromParams(const ParamValues& v) {
  PaperNumbers p;
  auto given = [&](const char* k) { return !v.where(k).file.empty(); };
  if (given("success_pct")) p.success_pct = v.number("success_pct");
  if (given("path_length_m")) p.path_length_m = v.numberList("path_length_m");
  if (given("cpu_ms")) p.cpu_ms = v.numberList("cpu_ms");
  return p;
}

const RowSpec* BenchConfig::findRow(const std::string& name) const {
  for (const RowSpec& r : rows)
    if (r.name == name) return &r;
  return nullptr;
}

namespace {

const ParamSchema& topSchema() {
  static const ParamSchema s{
      stringParam("name", std::nullopt, "the experiment's name (summary, ompl.log)"),
      stringParam("base", std::nullopt,
                  "pipeline config every planner starts from (relative to this file); its "
                  "cost model and vehicle place the start-goal pairs"),
  };
  return s;
}

const ParamSchema& plannerSchema() {
  static const ParamSchema s{
      stringParam("name", std::nullopt, "short name: letters, digits, _ . -"),
      stringParam("label", std::string(""), "the name the tables print; default: name"),
      stringParam("config", std::string(""),
                  "a full pipeline config for this planner (relative to this file); "
                  "default: base"),
  };
  return s;
}

const ParamSchema& sweepSchema() {
  static const ParamSchema s{stringParam("name", std::nullopt, "the sweep's name")};
  return s;
}

const ParamSchema& variantSchema() {
  static const ParamSchema s{
      stringParam("name", std::nullopt, "short name: letters, digits, _ . -"),
      stringParam("label", std::string(""), "the name the tables print; default: name"),
  };
  return s;
}

bool safeName(const std::string& n) {
  return !n.empty() && std::all_of(n.begin(), n.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

struct PlannerEntry {
  std::string name, label;
  fs::path config;
  YamlNode overrides;
  PaperNumbers paper;
  SourceMark where;
};

struct VariantEntry {
  std::string name, label;
  YamlNode overrides;
};

// The bench file's own sections (everything but the pipeline configs it names).
class Reader {
 public:
  Reader(const fs::path& file, Diagnostics& diags) : file_(file), diags_(diags) {}

  void read(const YamlNode& root, BenchConfig& b);
  const YamlNode& overrides() const { return overrides_; }
  const fs::path& base() const { return base_; }
  const std::vector<PlannerEntry>& planners() const { return planners_; }
  const std::vector<VariantEntry>& variants() const { return variants_; }

 private:
  const YamlEntry* find(const std::vector<YamlEntry>& top, const std::string& key) const {
    for (const auto& e : top)
      if (e.key == key) return &e;
    return nullptr;
  }
  ParamValues section(const std::vector<YamlEntry>& top, const std::string& name,
                      const ParamSchema& schema) {
    const YamlEntry* e = find(top, name);
    if (!e) return ParamValues::defaultsOf(schema);
    return validateSection(mappingEntries(e->value, name, diags_), schema, e->value.mark(), name,
                           diags_);
  }
  template <class T>
  T convert(const ParamValues& v) {
    try {
      return T::fromParams(v);
    } catch (const InputError& e) {
      diags_.error({}, e.what());
      return T{};
    }
  }
  fs::path relative(const std::string& p) const {
    return p.empty() || fs::path(p).is_absolute() ? fs::path(p) : file_.parent_path() / p;
  }
  void readPlanners(const YamlEntry* e, const SourceMark& root);
  void readSweep(const YamlEntry* e);

  fs::path file_;
  Diagnostics& diags_;
  YamlNode overrides_;
  fs::path base_;
  std::vector<PlannerEntry> planners_;
  std::vector<VariantEntry> variants_;
  std::string sweep_name_;
};

void Reader::read(const YamlNode& root, BenchConfig& b) {
  const auto top = mappingEntries(root, "bench config", diags_);
  static const std::set<std::string> kSections{"overrides", "maps",     "pairs", "trial",
                                               "output",    "planners", "sweep"};
  const ParamValues v =
      validateSection(top, topSchema(), root.mark(), "bench config", diags_, kSections);
  if (v.has("name")) b.name = v.string("name");
  if (v.has("base")) base_ = relative(v.string("base"));
  if (!safeName(b.name) && !b.name.empty())
    diags_.error(v.where("name"), "name: letters, digits, _ . - only (it names files)");
  if (const YamlEntry* o = find(top, "overrides")) overrides_ = o->value;
  b.maps = convert<MapsSpec>(section(top, "maps", MapsSpec::schema()));
  if (const YamlEntry* m = find(top, "maps")) b.maps.where = m->value.mark();
  b.pairs = convert<PairsSpec>(section(top, "pairs", PairsSpec::schema()));
  b.trial = convert<TrialLimits>(section(top, "trial", TrialLimits::schema()));
  b.output = convert<OutputSpec>(section(top, "output", OutputSpec::schema()));
  readPlanners(find(top, "planners"), root.mark());
  readSweep(find(top, "sweep"));
  b.sweep = sweep_name_;
}

void Reader::readPlanners(const YamlEntry* e, const SourceMark& root) {
  if (!e) {
    diags_.error(root, "missing required section 'planners' (a list of {name, config, ...})");
    return;
  }
  if (!e->value.node.IsSequence() || e->value.node.size() == 0) {
    diags_.error(e->value.mark(),
                 "planners: a non-empty list of {name:, label:, config:, "
                 "overrides:, paper:}");
    return;
  }
  std::set<std::string> names;
  std::size_t i = 0;
  for (const auto& item : e->value.node) {
    const YamlNode node{item, e->value.file};
    const std::string what = "planners[" + std::to_string(i++) + "]";
    const auto entries = mappingEntries(node, what, diags_);
    if (!item.IsMap()) continue;
    const ParamValues v = validateSection(entries, plannerSchema(), node.mark(), what, diags_,
                                          {"overrides", "paper"});
    PlannerEntry p;
    p.where = node.mark();
    if (v.has("name")) p.name = v.string("name");
    p.label = v.string("label").empty() ? p.name : v.string("label");
    p.config = relative(v.string("config"));
    for (const auto& x : entries) {
      if (x.key == "overrides") p.overrides = x.value;
      if (x.key == "paper")
        p.paper = convert<PaperNumbers>(
            validateSection(mappingEntries(x.value, what + ".paper", diags_),
                            PaperNumbers::schema(), x.value.mark(), what + ".paper", diags_));
    }
    if (!p.name.empty() && !safeName(p.name))
      diags_.error(v.where("name"), what +
                                        ".name: letters, digits, _ . - only (it names files "
                                        "and --trial MAP:PAIR:PLANNER)");
    else if (!p.name.empty() && !names.insert(p.name).second)
      diags_.error(v.where("name"), what + ".name: a second planner named '" + p.name + "'");
    planners_.push_back(std::move(p));
  }
}

void Reader::readSweep(const YamlEntry* e) {
  if (!e) return;
  const auto entries = mappingEntries(e->value, "sweep", diags_);
  const ParamValues v =
      validateSection(entries, sweepSchema(), e->value.mark(), "sweep", diags_, {"variants"});
  if (v.has("name")) sweep_name_ = v.string("name");
  const YamlEntry* list = find(entries, "variants");
  if (!list || !list->value.node.IsSequence() || list->value.node.size() == 0) {
    diags_.error(list ? list->value.mark() : e->value.mark(),
                 "sweep.variants: a non-empty list of {name:, label:, overrides:}");
    return;
  }
  std::set<std::string> names;
  std::size_t i = 0;
  for (const auto& item : list->value.node) {
    const YamlNode node{item, list->value.file};
    const std::string what = "sweep.variants[" + std::to_string(i++) + "]";
    const auto fields = mappingEntries(node, what, diags_);
    if (!item.IsMap()) continue;
    const ParamValues vv =
        validateSection(fields, variantSchema(), node.mark(), what, diags_, {"overrides"});
    VariantEntry var;
    if (vv.has("name")) var.name = vv.string("name");
    var.label = vv.string("label").empty() ? var.name : vv.string("label");
    for (const auto& x : fields)
      if (x.key == "overrides") var.overrides = x.value;
    if (!var.name.empty() && !safeName(var.name))
      diags_.error(vv.where("name"), what + ".name: letters, digits, _ . - only");
    else if (!var.name.empty() && !names.insert(var.name).second)
      diags_.error(vv.where("name"), what + ".name: a second variant named '" + var.name + "'");
    variants_.push_back(std::move(var));
  }
}

PipelineConfig loadPipeline(const fs::path& file, PluginRegistry& registry) {
  return loadPipelineConfig(file, registry, sim::simSections());
}

void checkRunnable(const PipelineConfig& c, const SourceMark& where, const std::string& what,
                   Diagnostics& diags) {
  if (!c.global_planner || !c.local_repairer || !c.primitives)
    diags.error(where, what +
                           ": the simulator drives the hybrid pipeline, which needs "
                           "primitives:, global_planner: and local_repairer: (" +
                           c.file.string() + " lacks one)");
}

std::string benchText(const BenchConfig& b) {
  char buf[256];
  std::snprintf(
      buf, sizeof buf,
      "maps=%d,%llu,%d,%d,%.17g,%.17g,%.17g\npairs=%d,%.17g,%.17g,%.17g,%d\ntrial=%.17g\n",
      b.maps.count, static_cast<unsigned long long>(b.maps.seed), b.maps.cells_x, b.maps.cells_y,
      b.maps.resolution_m, b.maps.density_min, b.maps.density_max, b.pairs.per_map,
      b.pairs.min_distance_m, b.pairs.max_distance_m, b.pairs.margin_m, b.pairs.max_attempts,
      b.trial.time_limit_s);
  std::string t = "name=" + b.name + "\n" + buf + "base:\n" + canonicalText(b.base);
  for (const RowSpec& r : b.rows)
    t += "row " + r.name + " label=" + r.label + ":\n" + canonicalText(r.config);
  return t;
}

}  // namespace

BenchConfig loadBenchConfig(const fs::path& file, PluginRegistry& registry) {
  Diagnostics diags;
  BenchConfig b;
  b.file = file;
  const YamlNode root = loadYamlFile(file, diags);
  Reader reader(file, diags);
  if (root.node && !root.node.IsMap())
    diags.error(root.mark(),
                "a bench config must be a mapping (name:, base:, maps:, pairs:, "
                "planners:)");
  else if (root.node)
    reader.read(root, b);
  diags.throwIfAny();

  b.base = loadPipeline(reader.base(), registry);
  applyOverrides(b.base, reader.overrides(), "overrides", registry, diags);
  if (b.base.map.type != "synthetic")
    diags.error(b.base.map.where,
                "the bench generates its maps: the base config's map: must be "
                "`type: synthetic` (it is '" +
                    b.base.map.type + "')");
  std::vector<VariantEntry> variants = reader.variants();
  if (variants.empty()) variants.push_back({});
  for (const VariantEntry& v : variants) {
    if (!v.name.empty()) b.variants.push_back(v.name);
    std::size_t i = 0;
    for (const PlannerEntry& p : reader.planners()) {
      const std::string what = "planners[" + std::to_string(i++) + "]";
      RowSpec row;
      row.planner = p.name;
      row.variant = v.name;
      row.name = v.name.empty() ? p.name : p.name + "@" + v.name;
      row.label = v.name.empty() ? p.label : p.label + " [" + v.label + "]";
      row.paper = v.name.empty() ? p.paper : PaperNumbers{};
      row.config = loadPipeline(p.config.empty() ? reader.base() : p.config, registry);
      applyOverrides(row.config, reader.overrides(), "overrides", registry, diags);
      applyOverrides(row.config, p.overrides, what + ".overrides", registry, diags);
      applyOverrides(row.config, v.overrides, "sweep variant '" + v.name + "' overrides", registry,
                     diags);
      checkRunnable(row.config, p.where, what, diags);
      b.rows.push_back(std::move(row));
    }
  }
  // The paper's protocol is 4 000 trials (~10 s each): a million is a typo, not a benchmark.
  constexpr double kMaxTrials = 1e6;
  if (const double trials = double(b.maps.count) * b.pairs.per_map * double(b.rows.size());
      trials > kMaxTrials)
    diags.error(b.maps.where,
                "maps.count x pairs.per_map x planners (x sweep variants) = " +
                    std::to_string(b.maps.count) + " x " + std::to_string(b.pairs.per_map) + " x " +
                    std::to_string(b.rows.size()) + " trials is beyond the limit of " +
                    std::to_string(std::int64_t(kMaxTrials)));
  diags.throwIfAny();
  b.hash = fnv1aHex(benchText(b));
  return b;
}

}  // namespace tp::bench
