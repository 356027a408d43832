#pragma once

#include <nlohmann/json.hpp>

#include "tp/map/layer.hpp"

namespace tp::hosts {

// min / max / mean over the finite cells, with the shares of unknown (NaN) and infinite
// (obstacle) cells, for JSON summaries.
nlohmann::json layerStats(const FloatLayer& layer);

}  // namespace tp::hosts
