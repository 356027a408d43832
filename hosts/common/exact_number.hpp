#pragma once

#include <optional>
#include <string>

namespace tp::hosts {

// A double as text that reads back bit-identical (%.17g), so that two result files can be
// compared byte for byte and a hash of a configuration does not depend on rounding.
std::string exactNumber(double d);
// "" for no value, the exact text otherwise.
std::string exactNumber(const std::optional<double>& d);

}  // namespace tp::hosts
