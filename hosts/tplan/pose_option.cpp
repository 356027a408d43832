#include "pose_option.hpp"

#include <cmath>
#include <sstream>

#include "tp/diagnostics.hpp"

namespace tp::cli {

Pose2 parsePoseOption(const std::string& text, const char* option) {
  std::stringstream in(text);
  double v[3];
  char comma1 = 0, comma2 = 0;
  in >> v[0] >> comma1 >> v[1] >> comma2 >> v[2];
  const bool ok = in && comma1 == ',' && comma2 == ',' && (in >> std::ws).eof() &&
                  std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
  if (!ok)
    throw InputError(std::string(option) + " '" + text +
                     "': expected X,Y,YAW as three finite numbers (m, m, rad), e.g. 1.5,-2,0.785");
  static_assert(kMaxPoseMagnitude == 1e9, "the message below says [-1e9, 1e9]");
  const char* names[3] = {"X", "Y", "YAW"};
  const char* units[3] = {"m", "m", "rad"};
  for (int i = 0; i < 3; ++i)
    if (std::abs(v[i]) > kMaxPoseMagnitude) {
      std::ostringstream what;
      what << option << " '" << text << "': " << names[i] << " = " << v[i] << ' ' << units[i]
           << " is out of range; allowed [-1e9, 1e9] " << units[i];
      throw InputError(what.str());
    }
  return {v[0], v[1], v[2]};
}

Query resolveQuery(const PipelineConfig& config, const std::string& start,
                   const std::string& goal) {
  auto pick = [&](const std::string& option_text, const std::optional<Pose2>& from_config,
                  const char* option, const char* key) {
    if (!option_text.empty()) return parsePoseOption(option_text, option);
    if (from_config) return *from_config;
    throw InputError(config.file.string() + ": no " + key + ": give " + option + " X,Y,YAW or a `" +
                     key + ": [x, y, yaw]` entry in the config");
  };
  return {pick(start, config.start, "--start", "start"), pick(goal, config.goal, "--goal", "goal")};
}

}  // namespace tp::cli
