#pragma once

#include <nlohmann/json.hpp>

#include "tp/map/layer.hpp"

namespace tp::hosts {

// min / max / mean over the finite cells, with the shares of unknown (NaN) and infinite
// (obstacle) cells, for JSON summaries.
nlohmann::json layerStats(const FloatLayer& layer);

// {source, cells, resolution_m, origin} of a map, the `map` object of the hosts' summaries.
nlohmann::json mapSummary(const std::string& source, const GridGeometry& geometry);

}  // namespace tp::hosts
