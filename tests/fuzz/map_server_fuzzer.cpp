// A ROS map_server map (YAML + image) through readOccupancyMap. The input is the YAML, a line
// "#--image--", then the image's bytes, written as map.pgm beside it (the seeds' YAML names it).
#include <cpl_conv.h>

#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "tp/io/occupancy_map_io.hpp"

namespace {
constexpr std::string_view kSplit = "\n#--image--\n";
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  CPLSetConfigOption("GDAL_PAM_ENABLED", "NO");
  if (const char* out = tp::fuzz::seedOutDir()) {
    // Seeds: maps written by the project's own writer, one per mode.
    namespace fs = std::filesystem;
    fs::create_directories(out);
    tp::TerrainMap map(tp::GridGeometry({1.0, -2.0}, 0.5, 7, 5));
    auto& occ = map.addFloatLayer(tp::layers::kOccupancy, 0.0f);
    occ(1, 1) = 1.0f;
    occ(3, 2) = tp::kUnknown;
    const fs::path dir = tp::fuzz::scratchDir() / "seed";
    fs::create_directories(dir);
    tp::writeOccupancyMap(map, tp::layers::kOccupancy, dir / "map.yaml", "map.pgm");
    auto slurp = [](const fs::path& f) {
      std::ifstream in(f, std::ios::binary);
      return std::string(std::istreambuf_iterator<char>(in), {});
    };
    const std::string yaml = slurp(dir / "map.yaml"), image = slurp(dir / "map.pgm");
    tp::fuzz::writeBytes(fs::path(out) / "written_trinary", yaml + std::string(kSplit) + image);
    for (const char* mode : {"scale", "raw"})
      tp::fuzz::writeBytes(fs::path(out) / (std::string("written_") + mode),
                           yaml + "mode: " + mode + "\nnegate: 1\n" + std::string(kSplit) + image);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = tp::fuzz::asText(data, size);
  const std::size_t split = text.find(kSplit);
  const auto dir = tp::fuzz::scratchDir();
  tp::fuzz::writeBytes(dir / "map.yaml", text.substr(0, split));
  tp::fuzz::writeBytes(dir / "map.pgm", split == std::string_view::npos
                                            ? std::string_view()
                                            : text.substr(split + kSplit.size()));
  tp::fuzz::expectOnlyInputError([&] { (void)tp::readOccupancyMap(dir / "map.yaml"); });
  return 0;
}
