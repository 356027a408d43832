#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "tp/diagnostics.hpp"
#include "tp/map/terrain_map.hpp"
#include "tp/params/param_schema.hpp"
#include "tp/params/param_values.hpp"

namespace tp {

// The `map:` section of a pipeline config after validation.
struct MapSourceSpec {
  std::string type;                // "synthetic", "files", "native"
  ParamValues params;              // validated against the type's schema
  SourceMark where;                // the section, for later errors
  std::filesystem::path base_dir;  // relative file names are resolved against this
};

// The most cells a map may have (8192 x 8192): a planning map holds about ten float layers, so
// this is about 2.7 GB already; larger asks are refused before anything is allocated.
inline constexpr std::int64_t kMaxMapCells = std::int64_t(1) << 26;

// A built-in way to obtain a TerrainMap. Map sources are core, not plugins: every host needs
// them and they have no planning policy in them.
struct MapSourceType {
  std::string type;
  std::string summary;
  ParamSchema schema;
  // Throws InputError (file name and reason) on unreadable or inconsistent input.
  std::function<TerrainMap(const ParamValues& params, const std::filesystem::path& base_dir,
                           std::uint64_t run_seed)>
      build;
  // Cross-field checks that need no file (sizes, sums); throws InputError naming the
  // parameters. Run at validation, so that `tplan validate` refuses what build() would.
  std::function<void(const ParamValues& params)> check;
};

const std::vector<MapSourceType>& mapSourceTypes();
const MapSourceType* findMapSourceType(const std::string& type);
std::vector<std::string> mapSourceTypeNames();

// Builds the map a spec describes; the error message is prefixed with the section's position.
TerrainMap buildMap(const MapSourceSpec& spec, std::uint64_t run_seed);

}  // namespace tp
