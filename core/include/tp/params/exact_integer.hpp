#pragma once

namespace tp {

// 2^53: every integer up to it survives a trip through a YAML number (a double), so it bounds
// every seed parameter.
inline constexpr double kMaxExactInteger = 9007199254740992.0;

}  // namespace tp
