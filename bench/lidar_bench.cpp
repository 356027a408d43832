// The LiDAR emulator's scan on the default synthetic world (1024 x 1024 cells at 0.1 m,
// Perlin ground + 3% obstacles raised 1 m), SPEC §6 sensor: 16 channels x 1080 azimuths.
// Run: build/bin/tp_bench --benchmark_filter=Lidar
#include <benchmark/benchmark.h>

// The emulator's include directory is on the path only where tp_sim_lidar is built.
#if __has_include("lidar_emulator.hpp")
#include "lidar_emulator.hpp"
#include "tp/io/synthetic_terrain.hpp"

namespace {

constexpr float kObstacleHeight = 1.0f;

// What the world builder gives the emulator: ground elevation plus obstacle heights.
struct BenchWorld {
  tp::TerrainMap map;
  tp::FloatLayer surface;
  BenchWorld() : map(tp::generateSyntheticTerrain(tp::SyntheticTerrainParams{})) {
    surface = map.floatLayer(tp::layers::kElevation);
    const tp::FloatLayer& occ = map.floatLayer(tp::layers::kOccupancy);
    for (std::size_t c = 0; c < surface.data().size(); ++c)
      surface.data()[c] += kObstacleHeight * occ.data()[c];
  }
};

const BenchWorld& lidarWorld() {
  static const BenchWorld w;
  return w;
}

// The vehicle at (x, y) on the bare ground there, heading `yaw`.
Eigen::Isometry3d poseAt(const tp::sim::LidarEmulator& lidar, double x, double y, double yaw) {
  const double z = lidarWorld().map.sampleBilinear(tp::layers::kElevation, {x, y});
  return lidar.sensorToWorld({x, y, z}, yaw, 0.0, 0.0);
}

void reportPerRay(benchmark::State& state, const tp::sim::LidarEmulator& lidar,
                  std::size_t points) {
  const double rays = double(lidar.rayCount()) * double(state.iterations());
  state.counters["time_per_ray"] =
      benchmark::Counter(rays, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["points_per_scan"] = double(points) / double(state.iterations());
}

void BM_LidarScanAtMapCentre(benchmark::State& state) {
  const tp::sim::LidarEmulator lidar({}, lidarWorld().map.geometry(), lidarWorld().surface);
  const Eigen::Isometry3d pose = poseAt(lidar, 51.2, 51.2, 0.0);
  std::mt19937_64 rng(1);
  std::size_t points = 0;
  for (auto _ : state) {
    const auto scan = lidar.scan(pose, 0.0, rng);
    points += scan.cloud.size();
    benchmark::DoNotOptimize(scan.cloud.points.data());
  }
  reportPerRay(state, lidar, points);
}
BENCHMARK(BM_LidarScanAtMapCentre)->Unit(benchmark::kMicrosecond);

// Poses on a 5 x 5 grid around the centre, headings varied, so no single view dominates.
void BM_LidarScanMovingPose(benchmark::State& state) {
  const tp::sim::LidarEmulator lidar({}, lidarWorld().map.geometry(), lidarWorld().surface);
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < 25; ++i)
    poses.push_back(poseAt(lidar, 41.2 + 5.0 * (i % 5), 41.2 + 5.0 * (i / 5), 0.7 * i));
  std::mt19937_64 rng(1);
  std::size_t points = 0, n = 0;
  for (auto _ : state) {
    const auto scan = lidar.scan(poses[n++ % poses.size()], 0.0, rng);
    points += scan.cloud.size();
    benchmark::DoNotOptimize(scan.cloud.points.data());
  }
  reportPerRay(state, lidar, points);
}
BENCHMARK(BM_LidarScanMovingPose)->Unit(benchmark::kMicrosecond);

// Once per world: the max-pyramid over the 1024 x 1024 surface.
void BM_LidarEmulatorBuild(benchmark::State& state) {
  for (auto _ : state) {
    const tp::sim::LidarEmulator lidar({}, lidarWorld().map.geometry(), lidarWorld().surface);
    benchmark::DoNotOptimize(&lidar);
  }
}
BENCHMARK(BM_LidarEmulatorBuild)->Unit(benchmark::kMillisecond);

}  // namespace
#endif
