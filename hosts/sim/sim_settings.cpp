#include "sim_settings.hpp"

namespace tp::sim {

const std::vector<ConfigSection>& simSections() {
  static const std::vector<ConfigSection> s{
      {"world", &WorldParams::schema()},
      {"prior", &PriorParams::schema()},
      {"lidar", &LidarParams::schema()},
      {"mapping", &perception::MappingParams::schema()},
      {"follower", &FollowerParams::schema()},
      {"judge", &JudgeParams::schema()},
      {"simulation", &SimulationParams::schema()},
  };
  return s;
}

namespace {

std::filesystem::path dirOf(const std::string& file) {
  return std::filesystem::path(file).parent_path();
}

// The world's soil table: the one `world.soil_table` names (relative to the file that says so),
// else the table of the config's soil_bekker term, so that truth and belief share the nominal
// values (data, not code: the judge still has its own soil mechanics).
WorldParams worldParams(const PipelineConfig& c) {
  const ParamValues& v = c.hostSection("world");
  const SourceMark written = v.where("soil_table");
  if (!written.file.empty()) return WorldParams::fromParams(v, dirOf(written.file));
  for (const PluginSlot& t : c.cost_terms)
    if (t.type == "soil_bekker" && t.params.has("table")) {
      WorldParams w = WorldParams::fromParams(v, dirOf(t.where.file));
      const std::filesystem::path table = t.params.string("table");
      w.soil_table = table.is_absolute() ? table : dirOf(t.where.file) / table;
      return w;
    }
  return WorldParams::fromParams(v, c.file.parent_path());
}

}  // namespace

SimSettings SimSettings::fromConfig(const PipelineConfig& c) {
  SimSettings s;
  s.world = worldParams(c);
  s.prior = PriorParams::fromParams(c.hostSection("prior"));
  s.lidar = LidarParams::fromParams(c.hostSection("lidar"));
  s.mapping = perception::MappingParams::fromParams(c.hostSection("mapping"));
  s.follower = FollowerParams::fromParams(c.hostSection("follower"));
  s.judge = JudgeParams::fromParams(c.hostSection("judge"));
  s.simulation = SimulationParams::fromParams(c.hostSection("simulation"));
  return s;
}

}  // namespace tp::sim
