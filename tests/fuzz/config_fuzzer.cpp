// A pipeline config through the loader and validator that `tplan validate` runs (core's
// sections, every plugin's schema, the simulator's sections), then the simulator's conversion
// that `tplan run` does next.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "sim_settings.hpp"
#include "tp/config/pipeline_config.hpp"

namespace {

namespace fs = std::filesystem;

// The config is written beside links to the project's configs/ folders, so that its
// `include: vehicles/jackal.yaml` and `table: soils/paper.yaml` resolve as in the repository.
const fs::path& configFile() {
  static const fs::path file = [] {
    const fs::path dir = tp::fuzz::scratchDir() / "configs";
    fs::create_directories(dir);
    for (const char* sub : {"vehicles", "soils", "primitives", "planners", "bench"})
      fs::create_directory_symlink(fs::path(TP_SOURCE_DIR) / "configs" / sub, dir / sub);
    return dir / "fuzz.yaml";
  }();
  return file;
}

tp::PluginRegistry& registry() {
  static tp::PluginRegistry* r = [] {
    auto* reg = new tp::PluginRegistry;  // kept to the end: plugins stay loaded
    reg->addDirectory(TP_FUZZ_PLUGIN_DIR);
    return reg;
  }();
  return *r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = tp::fuzz::asText(data, size);
  // plugin_dirs loads every shared library in the named directory into this process: that is
  // the feature (SPEC §8), not a reader, and it would make the registry differ between runs.
  if (text.find("plugin_dirs") != std::string_view::npos) return -1;
  tp::fuzz::writeBytes(configFile(), text);
  tp::fuzz::expectOnlyInputError([&] {
    const tp::PipelineConfig config =
        tp::loadPipelineConfig(configFile(), registry(), tp::sim::simSections());
    (void)tp::sim::SimSettings::fromConfig(config);
  });
  return 0;
}
