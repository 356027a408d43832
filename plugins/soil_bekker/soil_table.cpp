#include "soil_table.hpp"

#include "tp/config/schema_validation.hpp"

namespace tp::soil {

namespace {

const ParamSchema& fileSchema() {
  static const ParamSchema s{
      stringParam("force_unit", std::string("N"), "unit of force in k_c and k_phi", {"N", "kN"}),
  };
  return s;
}

const ParamSchema& entrySchema() {
  static const ParamSchema s{
      numberParam("k_c", std::nullopt, "force/m^(n+1)", 0.0, std::nullopt, "cohesive modulus"),
      numberParam("k_phi", std::nullopt, "force/m^(n+2)", 0.0, std::nullopt, "frictional modulus"),
      numberParam("n", std::nullopt, "1", 1e-6, std::nullopt, "sinkage exponent, < 2"),
      stringParam("source", std::string(), "where the values come from"),
  };
  return s;
}

SoilEntry readEntry(const YamlEntry& e, double force_scale, double b, Diagnostics& diags) {
  const std::size_t before = diags.size();
  const auto values = validateSection(mappingEntries(e.value, "soil '" + e.key + "'", diags),
                                      entrySchema(), e.value.mark(), "soils." + e.key, diags);
  SoilEntry out;
  out.where = e.key_mark;
  if (diags.size() != before) return out;
  out.params = {values.number("k_c") * force_scale, values.number("k_phi") * force_scale,
                values.number("n")};
  out.source = values.string("source");
  if (auto why = checkSoil(out.params, b))
    diags.error(e.value.mark(), "soils." + e.key + ": " + *why);
  return out;
}

}  // namespace

std::map<std::string, SoilEntry> loadSoilTable(const std::filesystem::path& file, double b) {
  Diagnostics diags;
  const YamlNode root = loadYamlFile(file, diags);
  std::map<std::string, SoilEntry> table;
  if (root.node) {
    const auto top = mappingEntries(root, "soil table", diags);
    const auto settings =
        validateSection(top, fileSchema(), root.mark(), "soil table", diags, {"soils"});
    const double scale =
        settings.has("force_unit") && settings.string("force_unit") == "kN" ? 1e3 : 1.0;
    const YamlEntry* soils = nullptr;
    for (const auto& e : top)
      if (e.key == "soils") soils = &e;
    if (!soils) diags.error(root.mark(), "soil table: missing required key 'soils'");
    if (soils)
      for (const auto& e : mappingEntries(soils->value, "soils", diags))
        table[e.key] = readEntry(e, scale, b, diags);
    if (soils && table.empty()) diags.error(soils->value.mark(), "soil table: no soils defined");
  }
  diags.throwIfAny();
  return table;
}

}  // namespace tp::soil
