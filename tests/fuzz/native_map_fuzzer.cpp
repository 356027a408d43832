// The native binary map cache through readNativeMap.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "tp/io/native_map_io.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* out = tp::fuzz::seedOutDir()) {
    std::filesystem::create_directories(out);
    tp::TerrainMap map(tp::GridGeometry({-3.0, 4.0}, 0.25, 6, 4));
    auto& z = map.addFloatLayer(tp::layers::kElevation, 1.5f);
    z(2, 3) = tp::kUnknown;
    auto& soil = map.addLabelLayer(tp::layers::kSoilLabel);
    soil.legend = {"gravel", "sand"};
    soil(1, 1) = 1;
    tp::writeNativeMap(map, std::filesystem::path(out) / "written.tpmap");
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto file = tp::fuzz::scratchDir() / "map.tpmap";
  tp::fuzz::writeBytes(file, tp::fuzz::asText(data, size));
  tp::fuzz::expectOnlyInputError([&] { (void)tp::readNativeMap(file); });
  return 0;
}
