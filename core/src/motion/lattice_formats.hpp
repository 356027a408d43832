#pragma once

// The two lattice file formats (internal to tp_core; tp/motion/lattice_file.hpp is the API).

#include <nlohmann/json.hpp>
#include <string>

#include "tp/motion/lattice_file.hpp"

namespace tp::lattice_formats {

inline constexpr const char* kNativeFormatName = "terrainplanner_lattice";
inline constexpr int kNativeVersion = 1;

bool isSmac(const nlohmann::json& j);
bool isNative(const nlohmann::json& j);

nlohmann::ordered_json toNative(const StateLattice& lattice, const std::string& generator);
LatticeFile fromNative(const nlohmann::json& j, const std::string& source);

nlohmann::ordered_json toSmac(const StateLattice& lattice);
LatticeFile fromSmac(const nlohmann::json& j, const std::string& source);

}  // namespace tp::lattice_formats
