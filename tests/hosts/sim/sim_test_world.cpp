#include "sim_test_world.hpp"

#include "test_support.hpp"
#include "tp/config/vehicle_file.hpp"

namespace tp::test {

Vehicle jackal() {
  return loadVehicleFile(std::filesystem::path(sourceDir()) / "configs" / "vehicles" /
                         "jackal.yaml");
}

TerrainMap truthPlane(int nx, int ny, double res, double a, double b, double k_c, double k_phi,
                      double n) {
  TerrainMap m(GridGeometry({0.0, 0.0}, res, nx, ny));
  FloatLayer& h = m.addFloatLayer(layers::kElevation, 0.0f);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const Eigen::Vector2d c = m.geometry().cellCenter({ix, iy});
      h(ix, iy) = float(a * c.x() + b * c.y());
    }
  m.addFloatLayer(layers::kOccupancy, 0.0f);
  m.addFloatLayer("true_k_c", float(k_c));
  m.addFloatLayer("true_k_phi", float(k_phi));
  m.addFloatLayer("true_n", float(n));
  return m;
}

}  // namespace tp::test
