// tplan steer: the exact shortest primitive between two states for a config's primitive set.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "pose_option.hpp"
#include "tp/config/pipeline_config.hpp"
#include "tp/motion/configured_primitive_set.hpp"
#include "tp/motion/primitive_sampler.hpp"

namespace tp::cli {

namespace {

using json = nlohmann::ordered_json;

// Poses of --json are at most this far apart (m).
constexpr double kPoseStep = 0.05;

json segmentsJson(const Primitive& p) {
  json segs = json::array();
  for (const auto& s : p.segments) {
    json j{
        {"type", std::string(1, s.type)}, {"length_m", s.length}, {"curvature_per_m", s.curvature}};
    if (p.speed_mps > 0) j["duration_s"] = std::abs(s.length) / p.speed_mps;
    segs.push_back(j);
  }
  return segs;
}

json posesJson(const Primitive& p) {
  json poses = json::array();
  for (const auto& s : samplePrimitive(p, kPoseStep)) {
    json j{{"x", s.pose.x},
           {"y", s.pose.y},
           {"yaw", s.pose.yaw},
           {"s", s.s},
           {"curvature_per_m", s.curvature},
           {"reverse", s.reverse}};
    if (p.speed_mps > 0) j["t_s"] = s.s / p.speed_mps;
    poses.push_back(j);
  }
  return poses;
}

json steerJson(const std::string& type, const PrimitiveSet& set, const Pose2& from, const Pose2& to,
               const Primitive& p) {
  json j{{"primitive_set", type},
         {"turning_radius_m", set.turningRadius()},
         {"allows_reverse", set.allowsReverse()},
         {"from", {from.x, from.y, from.yaw}},
         {"to", {to.x, to.y, to.yaw}},
         {"word", p.word},
         {"length_m", p.length()},
         {"segments", segmentsJson(p)},
         {"poses", posesJson(p)}};
  if (p.speed_mps > 0) {
    j["speed_mps"] = p.speed_mps;
    j["duration_s"] = p.length() / p.speed_mps;
  }
  return j;
}

void printSteer(const std::string& type, const PrimitiveSet& set, const Primitive& p) {
  std::cout << std::setprecision(6) << type << " (R_min " << set.turningRadius() << " m"
            << (set.allowsReverse() ? ", with reverse" : ", forward only") << "): " << p.word
            << ", " << p.length() << " m";
  if (p.speed_mps > 0)
    std::cout << ", " << p.length() / p.speed_mps << " s at " << p.speed_mps << " m/s";
  std::cout << "\n";
  for (const auto& s : p.segments)
    std::cout << "  " << s.type << "  " << std::showpos << s.length << std::noshowpos << " m"
              << (s.type == 'S' ? "" : "  (curvature " + std::to_string(s.curvature) + " 1/m)")
              << "\n";
}

}  // namespace

Action addSteerCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "steer",
      "Print the exact shortest primitive between two states for a config's primitive set");
  struct Options {
    std::string config, from, to;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("CONFIG", o->config, "Pipeline config (YAML) with a primitives: section")
      ->required();
  cmd->add_option("--from", o->from, "Start state X,Y,YAW (m, m, rad)")->required();
  cmd->add_option("--to", o->to, "Goal state X,Y,YAW (m, m, rad)")->required();
  cmd->add_flag("--json", o->json, "Print JSON: word, segments, poses every <= 0.05 m");
  return [o] {
    const Pose2 from = parsePoseOption(o->from, "--from"), to = parsePoseOption(o->to, "--to");
    PluginRegistry registry;
    registry.addDefaultDirectories();
    const PipelineConfig config = loadConfig(o->config, registry);
    const auto set = makeConfiguredPrimitiveSet(config, registry);
    const auto primitive = set->steer(from, to);
    if (!primitive) {
      std::cerr << config.primitives->type << ": no primitive joins these states\n";
      return int(kJobFailed);
    }
    if (o->json)
      std::cout << steerJson(config.primitives->type, *set, from, to, *primitive).dump(2) << "\n";
    else
      printSteer(config.primitives->type, *set, *primitive);
    return int(kOk);
  };
}

}  // namespace tp::cli
