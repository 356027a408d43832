#pragma once

#include <string>

#include "tp/config/pipeline_config.hpp"
#include "tp/geometry/pose.hpp"

namespace tp::cli {

// "X,Y,YAW" in m, m, rad, as --from/--to/--start/--goal take it; InputError naming the option
// otherwise.
Pose2 parsePoseOption(const std::string& text, const char* option);

struct Query {
  Pose2 start, goal;
};
// The options' poses where given, else the config's start: and goal:; InputError when neither.
Query resolveQuery(const PipelineConfig& config, const std::string& start, const std::string& goal);

}  // namespace tp::cli
