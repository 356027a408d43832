#include "soil_table_file.hpp"

#include "tp/config/schema_validation.hpp"

namespace tp::sim {

namespace {

const ParamSchema& fileSchema() {
  static const ParamSchema s{
      stringParam("force_unit", std::string("N"), "unit of force in k_c and k_phi", {"N", "kN"}),
  };
  return s;
}

// n < 2: the classical rigid-wheel sinkage has a (3 - n) factor and diverges as n -> 2 (SPEC §3).
const ParamSchema& entrySchema() {
  static const ParamSchema s{
      numberParam("k_c", std::nullopt, "force/m^(n+1)", 0.0, std::nullopt, "cohesive modulus"),
      numberParam("k_phi", std::nullopt, "force/m^(n+2)", 0.0, std::nullopt, "frictional modulus"),
      numberParam("n", std::nullopt, "1", 1e-6, std::nullopt, "sinkage exponent, < 2"),
      stringParam("source", std::string(), "where the values come from"),
  };
  return s;
}

void readEntry(const YamlEntry& e, double force_scale, SoilTable& table, Diagnostics& diags) {
  const std::size_t before = diags.size();
  const ParamValues v = validateSection(mappingEntries(e.value, "soil '" + e.key + "'", diags),
                                        entrySchema(), e.value.mark(), "soils." + e.key, diags);
  if (diags.size() != before) return;
  if (v.number("n") >= 2.0) {
    diags.error(v.where("n"),
                "soils." + e.key + ".n: must be < 2, got " + formatParamValue(v.number("n")));
    return;
  }
  SoilTableEntry& out = table[e.key];
  out.nominal = {v.number("k_c") * force_scale, v.number("k_phi") * force_scale, v.number("n")};
  out.source = v.string("source");
  out.where = e.key_mark;
}

}  // namespace

SoilTable readSoilTable(const std::filesystem::path& file) {
  Diagnostics diags;
  const YamlNode root = loadYamlFile(file, diags);
  SoilTable table;
  if (root.node) {
    const auto top = mappingEntries(root, "soil table", diags);
    const ParamValues settings =
        validateSection(top, fileSchema(), root.mark(), "soil table", diags, {"soils"});
    const double scale = settings.string("force_unit") == "kN" ? 1e3 : 1.0;
    const YamlEntry* soils = nullptr;
    for (const auto& e : top)
      if (e.key == "soils") soils = &e;
    if (!soils) {
      diags.error(root.mark(), "soil table: missing required key 'soils'");
    } else {
      for (const auto& e : mappingEntries(soils->value, "soils", diags))
        readEntry(e, scale, table, diags);
      if (table.empty() && diags.empty())
        diags.error(soils->value.mark(), "soil table: no soils defined");
    }
  }
  diags.throwIfAny();
  return table;
}

}  // namespace tp::sim
