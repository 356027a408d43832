// A lattice primitive file (Nav2 Smac's JSON or TerrainPlanner's own) through
// parseLatticeFile, then latticeFromFile as a primitive set loads it.
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "tp/motion/lattice_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(tp::fuzz::asText(data, size));
  tp::fuzz::expectOnlyInputError([&] {
    const tp::LatticeFile file = tp::parseLatticeFile(text, "fuzz.json");
    const double radius = file.turning_radius_m > 0 && std::isfinite(file.turning_radius_m)
                              ? file.turning_radius_m
                              : 1.0;
    (void)tp::latticeFromFile(file, radius, size % 2 == 1);
  });
  return 0;
}
