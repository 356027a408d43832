#include "tp/config/pipeline_config.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include "tp/config/schema_validation.hpp"
#include "tp/diagnostics.hpp"
#include "tp/params/exact_integer.hpp"

namespace tp {

namespace fs = std::filesystem;

namespace {

const ParamSchema& topLevelSchema() {
  static const ParamSchema s{
      stringListParam("plugin_dirs", std::vector<std::string>{},
                      "extra plugin directories, searched after the defaults"),
      integerParam("seed", 1, 0, kMaxExactInteger, "seed of every random choice in the run"),
      numberListParam("start", std::vector<double>{}, "m, m, rad", std::nullopt, -kMaxPoseMagnitude,
                      kMaxPoseMagnitude, "start pose [x, y, yaw]"),
      numberListParam("goal", std::vector<double>{}, "m, m, rad", std::nullopt, -kMaxPoseMagnitude,
                      kMaxPoseMagnitude, "goal pose [x, y, yaw]"),
  };
  return s;
}

// Sections that hold mappings or lists and are checked by their own code below.
const std::set<std::string> kSections{"vehicle",        "map",        "cost_model",
                                      "cost_terms",     "primitives", "global_planner",
                                      "local_repairer", "hybrid"};

struct Loader {
  PluginRegistry& registry;
  Diagnostics& diags;
  const std::vector<ConfigSection>& host_sections;
  PipelineConfig config;

  const YamlEntry* section(const std::vector<YamlEntry>& top, const std::string& name) {
    for (const auto& e : top)
      if (e.key == name) return &e;
    return nullptr;
  }

  void readTopLevel(const YamlNode& root, const std::vector<YamlEntry>& top);
  void readPluginDirs(const ParamValues& values, const fs::path& base);
  void readVehicle(const std::vector<YamlEntry>& top, const SourceMark& root_mark);
  void readMap(const std::vector<YamlEntry>& top, const SourceMark& root_mark);
  std::optional<PluginSlot> readSlot(const YamlNode& node, PluginKind kind,
                                     const std::string& what);
  void readCostTerms(const YamlEntry& entry);
  ParamValues readFlatSection(const std::vector<YamlEntry>& top, const std::string& name,
                              const ParamSchema& schema);
  std::optional<Pose2> pose(const ParamValues& v, const std::string& name);
};

std::optional<Pose2> Loader::pose(const ParamValues& v, const std::string& name) {
  const auto& l = v.numberList(name);
  if (l.empty()) return std::nullopt;
  if (l.size() != 3) {
    diags.error(v.where(name), name + ": expected [x, y, yaw] (m, m, rad), got " +
                                   std::to_string(l.size()) + " numbers");
    return std::nullopt;
  }
  return Pose2{l[0], l[1], l[2]};
}

void Loader::readPluginDirs(const ParamValues& values, const fs::path& base) {
  for (const auto& d : values.stringList("plugin_dirs")) {
    fs::path p = d;
    if (p.is_relative()) p = base / p;
    config.plugin_dirs.push_back(p.lexically_normal());
    const std::size_t before = registry.problems().size();
    registry.addDirectory(config.plugin_dirs.back());
    for (std::size_t i = before; i < registry.problems().size(); ++i)
      if (registry.problems()[i].file == config.plugin_dirs.back())
        diags.error(values.where("plugin_dirs"), "plugin_dirs: " + registry.problems()[i].str());
  }
}

void Loader::readVehicle(const std::vector<YamlEntry>& top, const SourceMark& root_mark) {
  const YamlEntry* e = section(top, "vehicle");
  if (!e) {
    diags.error(root_mark,
                "missing required section 'vehicle' (e.g. vehicle: {include: "
                "vehicles/jackal.yaml})");
    return;
  }
  const auto entries = mappingEntries(e->value, "vehicle", diags);
  const std::size_t before = diags.size();
  config.vehicle_params =
      validateSection(entries, Vehicle::schema(), e->value.mark(), "vehicle", diags);
  if (diags.size() != before) return;
  try {
    config.vehicle = Vehicle::fromParams(config.vehicle_params);
  } catch (const InputError& ex) {
    diags.error(e->value.mark(), ex.what());
  }
}

void Loader::readMap(const std::vector<YamlEntry>& top, const SourceMark& root_mark) {
  const YamlEntry* e = section(top, "map");
  if (!e) {
    diags.error(root_mark, "missing required section 'map' (types: " +
                               joinedNames(mapSourceTypeNames()) + ")");
    return;
  }
  const auto entries = mappingEntries(e->value, "map", diags);
  config.map.where = e->value.mark();
  config.map.base_dir = e->value.dir();
  auto type_it =
      std::find_if(entries.begin(), entries.end(), [](auto& x) { return x.key == "type"; });
  if (type_it == entries.end()) {
    diags.error(e->value.mark(), "map: missing required key 'type'");
    return;
  }
  config.map.type = type_it->value.node.Scalar();
  const MapSourceType* t = findMapSourceType(config.map.type);
  if (!t) {
    std::string msg = "map: unknown map source type '" + config.map.type +
                      "' (known: " + joinedNames(mapSourceTypeNames()) + ")";
    const std::string near = closestMatch(config.map.type, mapSourceTypeNames());
    if (!near.empty()) msg += "; did you mean '" + near + "'?";
    diags.error(type_it->value.mark(), msg);
    return;
  }
  const std::size_t before = diags.size();
  config.map.params = validateSection(entries, t->schema, e->value.mark(), "map (" + t->type + ")",
                                      diags, {"type"});
  if (diags.size() != before || !t->check) return;
  try {
    t->check(config.map.params);
  } catch (const InputError& ex) {
    diags.error(e->value.mark(), "map (" + t->type + "): " + ex.what());
  }
}

std::optional<PluginSlot> Loader::readSlot(const YamlNode& node, PluginKind kind,
                                           const std::string& what) {
  const auto entries = mappingEntries(node, what, diags);
  PluginSlot slot;
  slot.kind = kind;
  slot.where = node.mark();
  const YamlEntry* type = nullptr;
  for (const auto& e : entries) {
    if (e.key == "type") type = &e;
    if (e.key == "name") slot.name = e.value.node.Scalar();
  }
  if (!node.node.IsMap()) return std::nullopt;
  if (!type) {
    diags.error(
        node.mark(), what + ": missing required key 'type' (known " + toString(kind) + " types: " +
                         [&] {
                           std::string s;
                           for (const auto& t : registry.typesOf(kind))
                             s += (s.empty() ? "" : ", ") + t;
                           return s.empty() ? std::string("none") : s;
                         }() +
                         ")");
    return std::nullopt;
  }
  slot.type = type->value.node.Scalar();
  if (slot.name.empty()) slot.name = slot.type;
  const PluginDescriptor* d = registry.find(kind, slot.type);
  if (!d) {
    diags.error(type->value.mark(), what + ": " + unknownPluginMessage(registry, kind, slot.type));
    return std::nullopt;
  }
  std::set<std::string> reserved{"type", "name"};
  if (kind == PluginKind::cost_term) {
    // The weight is the framework's (lambda in J(e)), not the plugin's.
    static const ParamSpec weight =
        numberParam("weight", 1.0, "1", 0.0, 1.0e6, "lambda of this term in J(e)");
    static const ParamSpec fuse =
        numberParam("fuse_weight", 1.0, "1", 0.0, 1.0e6, "factor of this term in c_total");
    reserved.insert({"weight", "fuse_weight"});
    for (const auto& e : entries) {
      if (e.key == "weight")
        if (auto v = convertParam(e.value, weight, what, diags)) slot.weight = std::get<double>(*v);
      if (e.key == "fuse_weight")
        if (auto v = convertParam(e.value, fuse, what, diags))
          slot.fuse_weight = std::get<double>(*v);
    }
  }
  slot.params = validateSection(entries, d->params, node.mark(), what + " (" + slot.type + ")",
                                diags, reserved);
  return slot;
}

void Loader::readCostTerms(const YamlEntry& entry) {
  if (!entry.value.node.IsSequence()) {
    diags.error(entry.value.mark(), "cost_terms must be a list of {type: ..., weight: ..., ...}");
    return;
  }
  std::set<std::string> names;
  std::size_t i = 0;
  for (const auto& item : entry.value.node) {
    const std::string what = "cost_terms[" + std::to_string(i++) + "]";
    auto slot = readSlot(YamlNode{item, entry.value.file}, PluginKind::cost_term, what);
    if (!slot) continue;
    if (!names.insert(slot->name).second)
      diags.error(slot->where, what + ": a second cost term named '" + slot->name +
                                   "'; give one of them a different `name:`");
    config.cost_terms.push_back(std::move(*slot));
  }
}

// A mapping of scalars checked against `schema`; absent, it takes the schema's defaults.
ParamValues Loader::readFlatSection(const std::vector<YamlEntry>& top, const std::string& name,
                                    const ParamSchema& schema) {
  const YamlEntry* e = section(top, name);
  if (!e) return ParamValues::defaultsOf(schema);
  return validateSection(mappingEntries(e->value, name, diags), schema, e->value.mark(), name,
                         diags);
}

void Loader::readTopLevel(const YamlNode& root, const std::vector<YamlEntry>& top) {
  std::set<std::string> reserved = kSections;
  for (const auto& s : host_sections) reserved.insert(s.name);
  const ParamValues values =
      validateSection(top, topLevelSchema(), root.mark(), "config", diags, reserved);
  config.seed = std::uint64_t(values.integer("seed"));
  // Plugin directories first: the plugin sections below are validated against what they hold.
  readPluginDirs(values, root.dir());
  config.start = pose(values, "start");
  config.goal = pose(values, "goal");
  readVehicle(top, root.mark());
  readMap(top, root.mark());
  config.cost_model = readFlatSection(top, "cost_model", costModelSchema());
  config.hybrid = readFlatSection(top, "hybrid", hybridSchema());
  for (const auto& s : host_sections)
    config.host_sections[s.name] = readFlatSection(top, s.name, *s.schema);
  if (const YamlEntry* e = section(top, "cost_terms")) readCostTerms(*e);
  const std::pair<const char*, PluginKind> singles[] = {
      {"primitives", PluginKind::primitive_set},
      {"global_planner", PluginKind::global_planner},
      {"local_repairer", PluginKind::local_repairer}};
  for (const auto& [name, kind] : singles) {
    const YamlEntry* e = section(top, name);
    if (!e) continue;
    auto slot = readSlot(e->value, kind, name);
    if (kind == PluginKind::primitive_set) config.primitives = slot;
    if (kind == PluginKind::global_planner) config.global_planner = slot;
    if (kind == PluginKind::local_repairer) config.local_repairer = slot;
  }
}

}  // namespace

const ParamSchema& costModelSchema() {
  static const ParamSchema s{
      numberParam("c_high", 1.0, "1", 0.0, 1.0e6, "a cell with c_total >= c_high is lethal"),
      numberParam("unknown_cost", 0.5, "1", 0.0, 1.0e6,
                  "c_total assumed for a cell whose cost is unknown (NaN); >= c_high forbids it"),
      integerParam("quadrature_order", 2, 1, 8,
                   "Gauss-Legendre points per sub-interval of J(e) (exact to degree 2m-1)"),
      numberParam("clearance_m", 0.0, "m", 0.0, 10.0,
                  "the body the planners keep off obstacles and lethal cells is the vehicle's "
                  "footprint grown by this on every side (the judge keeps the true one)"),
  };
  return s;
}

const ParamSchema& hybridSchema() {
  static const ParamSchema s{
      numberParam("epsilon", 0.02, "1", 0.0, 10.0,
                  "repair when the remaining committed path's J rises by this fraction"),
      numberParam("splice_ahead_m", 1.0, "m", 0.0, 100.0,
                  "a detour leaves the committed path at the first lattice state this far ahead "
                  "of the vehicle"),
      numberParam("repair_time_s", 1.0, "s", 1e-4, 60.0,
                  "wall time one local repair may take over all its ticks before a re-seed"),
      numberParam("repair_slice_s", 0.004, "s", 1e-5, 60.0,
                  "one tick's share of a repair; the rest goes on in the next ticks"),
      integerParam("repair_slice_iterations", 0, 0, 1e12,
                   "one tick's share in the repairer's iterations (expansions); 0 = time only. "
                   "Set it for bit-for-bit repeatable runs"),
      numberParam("brake_distance_m", 3.0, "m", 0.0, 1.0e4,
                  "a blockage closer than this is repaired within one tick"),
      integerParam("reseed_iterations", 0, 0, 1e12,
                   "iteration budget of a re-seed; 0 = the planner's own"),
      numberParam("reseed_time_s", 2.0, "s", 1e-3, 600.0, "time budget of a global re-seed"),
      integerParam("fusion_cells_per_tick", 0, 0, 1e9,
                   "map changes are fused into the costs this many cells a tick (bands of "
                   "rows; the costs lag by a few ticks); 0 = a whole delivery in its tick"),
      numberParam("backtrack_m", 3.0, "m", 0.0, 100.0,
                  "when no global path leads out from the vehicle, it backs up this far along "
                  "the trail it drove (all of a shorter trail, if 0.5 m at least) and re-seeds "
                  "from there; 0 = never"),
      integerParam("max_backtracks", 3, 0, 1000, "backtracks in one run, at most"),
      numberParam("lookahead_m", 15.0, "m", 0.5, 1.0e4,
                  "triggers look this far along the committed path; keep it below the "
                  "repairer's horizon so that a detour can rejoin behind what it avoids"),
  };
  return s;
}

const ParamValues& PipelineConfig::hostSection(const std::string& name) const {
  const auto it = host_sections.find(name);
  if (it == host_sections.end())
    throw std::out_of_range("config section '" + name + "' was not declared by the host");
  return it->second;
}

PipelineConfig loadPipelineConfig(const fs::path& file, PluginRegistry& registry,
                                  const std::vector<ConfigSection>& host_sections) {
  Diagnostics diags;
  Loader loader{registry, diags, host_sections, {}};
  loader.config.file = file;
  const YamlNode root = loadYamlFile(file, diags);
  if (root.node) {
    if (!root.node.IsMap()) {
      diags.error(root.mark(), "a pipeline config must be a mapping (vehicle:, map:, ...)");
    } else {
      loader.readTopLevel(root, mappingEntries(root, "config", diags));
    }
  }
  diags.throwIfAny();
  return std::move(loader.config);
}

}  // namespace tp
