#include "config_overrides.hpp"

#include <algorithm>

#include "sim_settings.hpp"
#include "tp/config/schema_validation.hpp"
#include "tp/diagnostics.hpp"

namespace tp::bench {

namespace {

void unknownKey(const YamlEntry& e, const std::string& section, std::vector<std::string> known,
                Diagnostics& diags) {
  std::string msg = section + ": unknown key '" + e.key + "'";
  const std::string near = closestMatch(e.key, known);
  msg += near.empty() ? " (known: " + joinedNames(known) + ")" : "; did you mean '" + near + "'?";
  diags.error(e.key_mark, msg);
}

// One key: converted and range-checked against its spec, written with the override's position
// (relative file names in it then resolve against the bench file).
void overrideKey(ParamValues& values, const ParamSchema& schema, const YamlEntry& e,
                 const std::string& section, Diagnostics& diags) {
  const ParamSpec* spec = schema.find(e.key);
  if (!spec) return unknownKey(e, section, schema.names(), diags);
  if (auto v = convertParam(e.value, *spec, section, diags)) values.set(e.key, *v, e.value.mark());
}

void overrideFlat(ParamValues& values, const ParamSchema& schema, const YamlNode& node,
                  const std::string& section, Diagnostics& diags,
                  const std::set<std::string>& forbidden = {}) {
  for (const YamlEntry& e : mappingEntries(node, section, diags)) {
    if (forbidden.count(e.key)) {
      diags.error(e.key_mark, section + "." + e.key +
                                  ": set by the bench for every map (maps:), not by an override");
      continue;
    }
    overrideKey(values, schema, e, section, diags);
  }
}

// The framework's own keys of a slot (the loader's reserved ones).
bool slotKey(const YamlEntry& e, PluginSlot& slot, const std::string& what, Diagnostics& diags) {
  if (e.key == "name") {
    slot.name = e.value.node.Scalar();
    return true;
  }
  if (slot.kind != PluginKind::cost_term || (e.key != "weight" && e.key != "fuse_weight"))
    return false;
  static const ParamSpec weight =
      numberParam("weight", 1.0, "1", 0.0, 1.0e6, "lambda of this term in J(e)");
  static const ParamSpec fuse =
      numberParam("fuse_weight", 1.0, "1", 0.0, 1.0e6, "factor of this term in c_total");
  if (auto v = convertParam(e.value, e.key == "weight" ? weight : fuse, what, diags)) {
    if (e.key == "weight")
      slot.weight = std::get<double>(*v);
    else
      slot.fuse_weight = std::get<double>(*v);
  }
  return true;
}

void overrideSlotParams(PluginSlot& slot, const PluginDescriptor& d,
                        const std::vector<YamlEntry>& entries, const std::string& what,
                        Diagnostics& diags) {
  const std::string section = what + " (" + slot.type + ")";
  for (const YamlEntry& e : entries) {
    if (e.key == "type" || slotKey(e, slot, what, diags)) continue;
    overrideKey(slot.params, d.params, e, section, diags);
  }
}

// A slot of another type: made from the override alone, as the loader makes one.
PluginSlot replacementSlot(PluginKind kind, const PluginDescriptor& d, const YamlNode& node,
                           const std::vector<YamlEntry>& entries, const std::string& what,
                           Diagnostics& diags) {
  PluginSlot slot;
  slot.kind = kind;
  slot.type = d.type;
  slot.name = d.type;
  slot.where = node.mark();
  std::set<std::string> reserved{"type", "name"};
  if (kind == PluginKind::cost_term) reserved.insert({"weight", "fuse_weight"});
  for (const YamlEntry& e : entries) slotKey(e, slot, what, diags);
  slot.params =
      validateSection(entries, d.params, node.mark(), what + " (" + d.type + ")", diags, reserved);
  return slot;
}

void overrideSlot(std::optional<PluginSlot>& slot, PluginKind kind, const YamlNode& node,
                  const std::string& what, const PluginRegistry& registry, Diagnostics& diags) {
  const auto entries = mappingEntries(node, what, diags);
  auto type = std::find_if(entries.begin(), entries.end(), [](auto& e) { return e.key == "type"; });
  const std::string wanted = type != entries.end() ? type->value.node.Scalar()
                             : slot                ? slot->type
                                                   : "";
  if (wanted.empty()) {
    diags.error(node.mark(), what + ": the config has no " + what + " section; give its type:");
    return;
  }
  const PluginDescriptor* d = registry.find(kind, wanted);
  if (!d) {
    diags.error(type != entries.end() ? type->value.mark() : node.mark(),
                what + ": " + unknownPluginMessage(registry, kind, wanted));
    return;
  }
  if (slot && slot->type == wanted)
    overrideSlotParams(*slot, *d, entries, what, diags);
  else
    slot = replacementSlot(kind, *d, node, entries, what, diags);
}

// The truth keeps the soil table of a removed soil term (the world falls back to the term's):
// written as the term wrote it, with the term's position, so it resolves against the same file
// (and hashes the same on every machine).
void keepWorldSoilTable(PipelineConfig& c, const PluginSlot& removed) {
  if (removed.type != "soil_bekker" || !removed.params.has("table")) return;
  ParamValues& world = c.host_sections.at("world");
  if (!world.where("soil_table").file.empty()) return;
  world.set("soil_table", removed.params.string("table"), removed.where);
}

void overrideCostTerms(PipelineConfig& c, const YamlNode& node, const std::string& what,
                       const PluginRegistry& registry, Diagnostics& diags) {
  for (const YamlEntry& e : mappingEntries(node, what, diags)) {
    auto term = std::find_if(c.cost_terms.begin(), c.cost_terms.end(),
                             [&](const PluginSlot& s) { return s.name == e.key; });
    if (term == c.cost_terms.end()) {
      std::vector<std::string> names;
      for (const PluginSlot& s : c.cost_terms) names.push_back(s.name);
      unknownKey(e, what + " (the config's cost terms)", names, diags);
      continue;
    }
    const std::string item = what + "." + e.key;
    if (e.value.node.IsScalar() &&
        (e.value.node.Scalar() == "off" || e.value.node.Scalar() == "false")) {
      const PluginSlot removed = *term;
      c.cost_terms.erase(term);
      if (c.host_sections.count("world")) keepWorldSoilTable(c, removed);
    } else if (e.value.node.IsMap()) {
      const PluginDescriptor* d = registry.find(PluginKind::cost_term, term->type);
      if (d) overrideSlotParams(*term, *d, mappingEntries(e.value, item, diags), item, diags);
    } else {
      diags.error(e.value.mark(), item + ": expected `off` or a mapping of the term's parameters");
    }
  }
}

void overrideVehicle(PipelineConfig& c, const YamlEntry& e, Diagnostics& diags) {
  const std::size_t before = diags.size();
  overrideFlat(c.vehicle_params, Vehicle::schema(), e.value, "vehicle", diags);
  if (diags.size() != before) return;
  try {
    c.vehicle = Vehicle::fromParams(c.vehicle_params);
  } catch (const InputError& ex) {
    diags.error(e.value.mark(), ex.what());
  }
}

void overrideSection(PipelineConfig& c, const YamlEntry& e, const std::string& what,
                     const PluginRegistry& registry, Diagnostics& diags) {
  const std::string& k = e.key;
  const std::string section = what + "." + k;
  if (k == "vehicle") return overrideVehicle(c, e, diags);
  if (k == "map") {
    const MapSourceType* t = findMapSourceType(c.map.type);
    if (t) overrideFlat(c.map.params, t->schema, e.value, section, diags, benchMapKeys());
    return;
  }
  if (k == "cost_model") return overrideFlat(c.cost_model, costModelSchema(), e.value, k, diags);
  if (k == "hybrid") return overrideFlat(c.hybrid, hybridSchema(), e.value, k, diags);
  if (k == "cost_terms") return overrideCostTerms(c, e.value, section, registry, diags);
  if (k == "primitives")
    return overrideSlot(c.primitives, PluginKind::primitive_set, e.value, k, registry, diags);
  if (k == "global_planner")
    return overrideSlot(c.global_planner, PluginKind::global_planner, e.value, k, registry, diags);
  if (k == "local_repairer")
    return overrideSlot(c.local_repairer, PluginKind::local_repairer, e.value, k, registry, diags);
  if (k == "seed" || k == "start" || k == "goal") {
    diags.error(e.key_mark, section + ": set by the bench for every trial (maps:, pairs:)");
    return;
  }
  // A simulator section: the schema the config was validated with.
  for (const ConfigSection& s : sim::simSections())
    if (s.name == k && c.host_sections.count(k))
      return overrideFlat(c.host_sections.at(k), *s.schema, e.value, k, diags);
  std::vector<std::string> known{"vehicle",    "map",        "cost_model",     "hybrid",
                                 "cost_terms", "primitives", "global_planner", "local_repairer"};
  for (const auto& [name, values] : c.host_sections) known.push_back(name);
  unknownKey(e, what, known, diags);
}

}  // namespace

const std::set<std::string>& benchMapKeys() {
  static const std::set<std::string> k{"cells_x", "cells_y", "resolution_m", "seed",
                                       "obstacle_density"};
  return k;
}

void applyOverrides(PipelineConfig& config, const YamlNode& overrides, const std::string& what,
                    const PluginRegistry& registry, Diagnostics& diags) {
  for (const YamlEntry& e : mappingEntries(overrides, what, diags))
    overrideSection(config, e, what, registry, diags);
}

}  // namespace tp::bench
