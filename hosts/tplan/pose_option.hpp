#pragma once

#include <string>

#include "tp/geometry/pose.hpp"

namespace tp::cli {

// "X,Y,YAW" in m, m, rad, as --from/--to/--start/--goal take it; InputError naming the option
// otherwise.
Pose2 parsePoseOption(const std::string& text, const char* option);

}  // namespace tp::cli
