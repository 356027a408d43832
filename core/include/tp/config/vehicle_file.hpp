#pragma once

#include <filesystem>

#include "tp/vehicle.hpp"

namespace tp {

// Reads a vehicle file (configs/vehicles/*.yaml) on its own, with the same checks as the
// `vehicle:` section of a pipeline config. Throws InputError listing every problem.
Vehicle loadVehicleFile(const std::filesystem::path& file);

}  // namespace tp
