// A soil table (configs/soils/*.yaml) through both of its readers: the soil_bekker plugin's
// (the planner's) and the simulator's own (the judge's, deliberately separate code).
#include <cstdint>

#include "fuzz_support.hpp"
#include "soil_table.hpp"
#include "soil_table_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto file = tp::fuzz::scratchDir() / "soils.yaml";
  tp::fuzz::writeBytes(file, tp::fuzz::asText(data, size));
  // 0.04 m: the Jackal's tyre width, which the plugin uses to check k_c + b k_phi > 0.
  tp::fuzz::expectOnlyInputError([&] { (void)tp::soil::loadSoilTable(file, 0.04); });
  tp::fuzz::expectOnlyInputError([&] { (void)tp::sim::readSoilTable(file); });
  return 0;
}
