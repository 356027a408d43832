#pragma once

#include <string>

namespace tp::hosts {

// What a layer means and its unit, for figure labels. Layers added by plugins the host does not
// know get their name only.
struct LayerInfo {
  std::string meaning;
  std::string unit;  // "m", "1" (dimensionless); "" when not known

  // "meaning [unit]"
  std::string label() const;
};

LayerInfo layerInfo(const std::string& layer);

}  // namespace tp::hosts
