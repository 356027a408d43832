#include "world_params.hpp"

#include "tp/diagnostics.hpp"
#include "tp/params/exact_integer.hpp"

namespace tp::sim {

const ParamSchema& WorldParams::schema() {
  const WorldParams d;
  static const ParamSchema s{
      stringParam("soil_table", d.soil_table.string(),
                  "soil lookup table (YAML, the soil_bekker format) with the nominal values, "
                  "relative to the config file"),
      numberListParam("soil_margin",
                      std::vector<double>{d.soil_margin.k_c, d.soil_margin.k_phi, d.soil_margin.n},
                      "1", 3, 0.0, 0.99,
                      "[k_c, k_phi, n] relative half-widths of the box the true soil parameters "
                      "of each patch are drawn from, uniformly"),
      integerParam("seed", d.seed, -1, kMaxExactInteger, "random seed; -1 uses the run's seed"),
      numberParam("obstacle_height_m", d.obstacle_height_m, "m", 0.0, 100.0,
                  "height of the occupied cells of a map that has no obstacle_height layer"),
  };
  return s;
}

WorldParams WorldParams::fromParams(const ParamValues& v, const std::filesystem::path& config_dir) {
  WorldParams p;
  p.soil_table = v.string("soil_table");
  if (p.soil_table.is_relative() && !config_dir.empty()) p.soil_table = config_dir / p.soil_table;
  const std::vector<double>& m = v.numberList("soil_margin");
  if (m.size() != 3)
    throw InputError("soil_margin must be 3 numbers [k_c, k_phi, n], got " +
                     std::to_string(m.size()));
  p.soil_margin = {m[0], m[1], m[2]};
  p.seed = v.integer("seed");
  p.obstacle_height_m = v.number("obstacle_height_m");
  return p;
}

std::uint64_t WorldParams::seedFor(std::uint64_t run_seed) const {
  return seed == -1 ? run_seed : std::uint64_t(seed);
}

}  // namespace tp::sim
