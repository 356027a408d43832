#include "replay_fixtures.hpp"

#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "ros_params.hpp"
#include "sim_settings.hpp"
#include "tp/io/map_source.hpp"
#include "tp/io/synthetic_terrain.hpp"

namespace tp::test {

namespace fs = std::filesystem;

std::string worldConfig(const std::string& extra, bool flat) {
  return tp::test::smallJackalScenario(flat ? "0.0" : "0.3", "{oracle: false}") + extra;
}

Loaded::Loaded(const std::string& text) {
  registry.addDirectory(tp::test::pluginDir());
  std::vector<ConfigSection> sections = sim::simSections();
  sections.push_back(rgator::replaySection());
  sections.push_back(rgator::rosSection());
  config = loadPipelineConfig(dir.write("replay.yaml", text), registry, sections);
}

pcl::PointCloud<pcl::PointXYZ> groundRing(double height, double range, int rings, int per_ring) {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int r = 0; r < rings; ++r) {
    const double radius = 1.0 + (range - 1.0) * r / std::max(1, rings - 1);
    for (int k = 0; k < per_ring; ++k) {
      const double a = 2.0 * M_PI * k / per_ring;
      c.push_back({float(radius * std::cos(a)), float(radius * std::sin(a)), float(-height)});
    }
  }
  return c;
}

std::string demReplayConfig(const fs::path& elevation, const std::string& map_options,
                            double resolution_m, int max_iterations, const std::string& extra) {
  const std::string r = std::to_string(resolution_m);
  return "seed: 1\nvehicle: {include: " + tp::test::sourceDir() +
         "/configs/vehicles/rgator.yaml}\nmap: {type: files, elevation: " + elevation.string() +
         ", " + map_options + "}\ncost_terms:\n  - {type: slope}\n" +
         "primitives: {type: dubins, lattice_resolution_m: " + r + ", heading_bins: 16}\n" +
         "global_planner: {type: vd_rrt_star, max_iterations: " + std::to_string(max_iterations) +
         "}\nlocal_repairer: {type: vd_dstar_lite, horizon_m: 30}\n" +
         "mapping: {octree_resolution_m: " + r + ", ground_radius_m: " + r +
         ", obstacle_max_height_m: 2.0, residual_spacing_m: " + r + ", max_range_m: 30}\n" +
         "replay: {rate_hz: 20, map_update_hz: 1}\n" + extra;
}

void writeStandingPoses(const fs::path& csv, const Eigen::Vector3d& at, double duration) {
  std::ofstream poses(csv);
  poses << "t,x,y,z,roll,pitch,yaw\n";
  for (int i = 0; i <= int(std::lround(duration * 10)); ++i)
    poses << 0.1 * i << ',' << at.x() << ',' << at.y() << ',' << at.z() << ",0,0,0\n";
}

fs::path lidarData(const std::string& name) { return tp::test::sharedDataDir() / "lidar" / name; }

std::vector<double> stamps(double from, double to, double step) {
  std::vector<double> s;
  for (int i = 0; from + i * step <= to + 1e-9; ++i) s.push_back(from + i * step);
  return s;
}

ManifestLog writeDrivingLog(const fs::path& dir, double duration,
                            const std::vector<double>& cloud_stamps, double speed, double x0,
                            double y0, const std::string& extra_yaml) {
  fs::create_directories(dir / "clouds");
  ManifestLog log;
  {
    std::ofstream poses(dir / "poses.csv");
    poses << "t,x,y,z,roll,pitch,yaw\n";
    for (double t : stamps(0.0, duration, 0.1))
      poses << t << ',' << x0 + speed * t << ',' << y0 << ",0,0,0,0\n";
  }
  std::string yaml =
      "format: terrainplanner-replay-manifest\nversion: 1\nposes: poses.csv\n"
      "sensor_extrinsic: {xyz: [0, 0, 0.5], rpy: [0, 0, 0]}\n" +
      extra_yaml + "clouds:\n";
  const auto ring = groundRing(0.5, 6.0);
  for (std::size_t i = 0; i < cloud_stamps.size(); ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "clouds/%04zu.pcd", i);
    pcl::io::savePCDFileBinary((dir / name).string(), ring);
    log.clouds.push_back(dir / name);
    char line[128];
    std::snprintf(line, sizeof line, "  - {t: %.17g, file: %s}\n", cloud_stamps[i], name);
    yaml += line;
  }
  log.manifest = dir / "manifest.yaml";
  std::ofstream(log.manifest) << yaml;
  return log;
}

TerrainMap truthWithBoulder(const PipelineConfig& config) {
  TerrainMap truth = buildMap(config.map, config.seed);
  FloatLayer& occ = truth.floatLayer(layers::kOccupancy);
  FloatLayer& height = truth.addFloatLayer(layers::kObstacleHeight, 0.0f);
  const GridGeometry& g = truth.geometry();
  for (int iy = 0; iy < g.ny(); ++iy)
    for (int ix = 0; ix < g.nx(); ++ix)
      if ((g.cellCenter({ix, iy}) - Eigen::Vector2d(16.0, 8.0)).norm() <= 0.8) {
        occ(ix, iy) = 1.0f;
        height(ix, iy) = 1.2f;
      }
  return truth;
}

}  // namespace tp::test
