// A vehicle file (configs/vehicles/*.yaml) through loadVehicleFile.
#include <cstdint>

#include "fuzz_support.hpp"
#include "tp/config/vehicle_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto file = tp::fuzz::scratchDir() / "vehicle.yaml";
  tp::fuzz::writeBytes(file, tp::fuzz::asText(data, size));
  tp::fuzz::expectOnlyInputError([&] { (void)tp::loadVehicleFile(file); });
  return 0;
}
