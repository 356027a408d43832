#pragma once

#include <filesystem>

#include "replay_log.hpp"

namespace tp::rgator {

// A hand-written YAML manifest for a log from another source (README.md has the format):
//
//   format: terrainplanner-replay-manifest
//   version: 1
//   poses: poses.csv                 # t,x,y,z,roll,pitch,yaw (s, m, rad; ENU, yaw CCW from +x)
//   sensor_extrinsic: {xyz: [0, 0, 1.2], rpy: [0, 0, 0]}   # sensor in the vehicle frame
//   clouds:
//     - {t: 0.0, file: clouds/a.pcd}                  # sensor frame, pose from poses.csv
//     - {t: 0.1, file: b.pcd, frame: world, pose: [x, y, z, roll, pitch, yaw]}
//   soil_labels:                                      # optional label rasters
//     - {t: 0.0, file: labels.tif, legend: labels.yaml}
//   goal: [x, y, yaw]                 # optional; else the config's
//   start: [x, y, yaw]                # optional; else the pose at start_s
//   start_s: 0.0                      # optional; else the first pose's stamp
//   end_s: 30.0                       # optional; else the last stamp of any input
//
// A cloud's sensor pose is its own `pose:` when given, else the vehicle pose interpolated from
// poses.csv at its stamp times the extrinsic. `frame: world` clouds hold world coordinates
// (an airborne or pre-registered cloud); they are moved into the sensor frame. Files are
// relative to the manifest. Every problem is an InputError naming the file and line.
ReplayLog readManifestLog(const std::filesystem::path& manifest);

}  // namespace tp::rgator
