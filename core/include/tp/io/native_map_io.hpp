#pragma once

#include <filesystem>

#include "tp/map/terrain_map.hpp"

namespace tp {

// The native map cache: a whole TerrainMap (geometry, CRS, every float and label layer with its
// legend) as little-endian binary with a CRC-32, for loading a prepared map fast. The byte
// layout is in docs/map-formats.md. Dirty regions are not stored.
inline constexpr std::uint32_t kNativeMapVersion = 1;

// Atomic: a failed write leaves no file and keeps any previous one. Throws InputError.
void writeNativeMap(const TerrainMap& map, const std::filesystem::path& file);

// Throws InputError naming the file for a missing, truncated, corrupted (CRC mismatch) or
// foreign file and for an unsupported version. Every size field is checked against the file
// length before anything is allocated.
TerrainMap readNativeMap(const std::filesystem::path& file);

}  // namespace tp
