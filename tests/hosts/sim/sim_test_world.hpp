#pragma once

#include "tp/map/terrain_map.hpp"
#include "tp/vehicle.hpp"

namespace tp::test {

// The shipped Jackal (configs/vehicles/jackal.yaml).
Vehicle jackal();

// A true world for the judge: `nx` x `ny` cells of `res` m, elevation z = a x + b y, no
// obstacles, one soil everywhere with the given true Bekker parameters.
TerrainMap truthPlane(int nx, int ny, double res, double a, double b, double k_c = 1.0e6,
                      double k_phi = 1.0e7, double n = 1.0);

}  // namespace tp::test
