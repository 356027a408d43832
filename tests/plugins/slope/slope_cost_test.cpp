#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "test_support.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp {
namespace {

class SlopeCostTest : public ::testing::Test {
 protected:
  std::shared_ptr<CostTerm> make(double tau = 1.0, double lethal = 0.7, int window = 0) {
    registry_.addDirectory(test::pluginDir());
    auto t = registry_.create<CostTerm>("slope");
    PluginContext c;
    c.params = ParamValues::defaultsOf(registry_.find(PluginKind::cost_term, "slope")->params);
    c.params.set("tau_slope", tau);
    c.params.set("lethal_slope_rad", lethal);
    c.params.set("fit_window_cells", std::int64_t(window));
    t->configure(c);
    return t;
  }

  template <class F>
  static TerrainMap terrain(double res, int n, F height) {
    TerrainMap m(GridGeometry({-n * res / 2, -n * res / 2}, res, n, n));
    auto& h = m.addFloatLayer(layers::kElevation);
    for (int iy = 0; iy < n; ++iy)
      for (int ix = 0; ix < n; ++ix) {
        const auto p = m.geometry().cellCenter({ix, iy});
        h(ix, iy) = float(height(p.x(), p.y()));
      }
    return m;
  }

  PluginRegistry registry_;
};

TEST_F(SlopeCostTest, ExactOnPlanesIncludingBordersAndSaturates) {
  auto slope = make(10.0);
  for (const auto& plane : {std::pair{0.1, -0.2}, {0.5, 0.3}, {-0.05, 0.0}}) {
    const double a = plane.first, b = plane.second;  // clang 14 cannot capture a binding
    TerrainMap m = terrain(0.5, 20, [&](double x, double y) { return a * x + b * y; });
    slope->update(m, m.geometry().full());
    for (float v : m.floatLayer(layers::kCSlope).data()) EXPECT_NEAR(v, std::hypot(a, b), 2e-5);
  }
  auto saturating = make(0.2);
  TerrainMap m = terrain(0.5, 10, [](double x, double) { return 0.5 * x; });
  saturating->update(m, m.geometry().full());
  for (float v : m.floatLayer(layers::kCSlope).data()) EXPECT_FLOAT_EQ(v, 0.2f);
}

TEST_F(SlopeCostTest, CentredErrorOnAGaussianHillShrinksFourfoldPerHalving) {
  auto slope = make(100.0);
  auto hill = [](double x, double y) { return 2.0 * std::exp(-(x * x + y * y) / 8.0); };
  auto gradNorm = [](double x, double y) {
    const double h = 2.0 * std::exp(-(x * x + y * y) / 8.0);
    return std::hypot(-x / 4.0 * h, -y / 4.0 * h);
  };
  // Error at the same interior world points (away from borders, where one-sided differences
  // are only first order) for cell sizes 0.4 and 0.2 m.
  auto maxError = [&](double res) {
    const int n = int(std::lround(16.0 / res));
    TerrainMap m = terrain(res, n, hill);
    slope->update(m, m.geometry().full());
    double err = 0;
    for (int iy = n / 4; iy < 3 * n / 4; ++iy)
      for (int ix = n / 4; ix < 3 * n / 4; ++ix) {
        const auto p = m.geometry().cellCenter({ix, iy});
        err =
            std::max(err, std::abs(m.floatLayer(layers::kCSlope)(ix, iy) - gradNorm(p.x(), p.y())));
      }
    return err;
  };
  const double ratio = maxError(0.4) / maxError(0.2);
  EXPECT_NEAR(ratio, 4.0, 0.2) << "second-order convergence expected";
}

TEST_F(SlopeCostTest, OneSidedNextToUnknownAndUnknownWhereUnobservable) {
  auto slope = make(10.0);
  TerrainMap m = terrain(1.0, 8, [](double x, double y) { return 0.3 * x + 0.1 * y; });
  auto& h = m.floatLayer(layers::kElevation);
  h(4, 4) = kUnknown;
  slope->update(m, m.geometry().full());
  const auto& c = m.floatLayer(layers::kCSlope);
  EXPECT_TRUE(std::isnan(c(4, 4)));
  EXPECT_NEAR(c(3, 4), std::hypot(0.3, 0.1), 1e-5);  // one-sided in x next to the hole
  EXPECT_NEAR(c(4, 3), std::hypot(0.3, 0.1), 1e-5);
}

TEST_F(SlopeCostTest, LethalAboveTheSlopeLimit) {
  auto slope = make(1.0, std::atan(0.4));
  TerrainMap m = terrain(1.0, 10, [](double x, double) { return x < 0 ? 0.2 * x : 0.6 * x; });
  slope->update(m, m.geometry().full());
  const auto& lethal = m.floatLayer("lethal_slope");
  EXPECT_EQ(lethal(1, 5), 0.0f);
  EXPECT_EQ(lethal(8, 5), 1.0f);
}

TEST_F(SlopeCostTest, ThePlaneFitIsExactOnPlanesAlsoAtBordersAndAroundHoles) {
  auto slope = make(10.0, 0.7, 3);
  EXPECT_EQ(slope->reach(), 3);
  TerrainMap m = terrain(0.1, 40, [](double x, double y) { return 0.3 * x - 0.2 * y + 1.0; });
  auto& h = m.floatLayer(layers::kElevation);
  for (int ix = 10; ix < 14; ++ix) h(ix, 20) = kUnknown;  // a hole in the middle
  slope->update(m, m.geometry().full());
  const auto& c = m.floatLayer(layers::kCSlope);
  for (int iy = 0; iy < 40; ++iy)
    for (int ix = 0; ix < 40; ++ix) {
      if (std::isnan(h(ix, iy))) {
        EXPECT_TRUE(std::isnan(c(ix, iy)));
        continue;
      }
      EXPECT_NEAR(c(ix, iy), std::hypot(0.3, 0.2), 1e-4) << ix << ", " << iy;
    }
}

// A LiDAR mosaic's height noise: on a 0.1 plane with 2 cm white noise, centred differences
// over 0.2 m put the slope off by ~0.14 (rms), as much as the slope itself; the 7 x 7 fit
// shrinks that by sqrt(7 * 28) / sqrt(2) ~ 9.9 (least-squares variance sigma^2 / sum dx^2).
TEST_F(SlopeCostTest, ThePlaneFitAveragesOutHeightNoise) {
  std::uint64_t state = 12345;
  auto gauss = [&] {  // Box-Muller on a fixed LCG: the same noise on every machine
    auto u = [&] {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      return (double(state >> 11) + 0.5) * 0x1.0p-53;
    };
    return std::sqrt(-2.0 * std::log(u())) * std::cos(2.0 * M_PI * u());
  };
  const TerrainMap noisy =
      terrain(0.1, 200, [&](double x, double) { return 0.1 * x + 0.02 * gauss(); });
  auto rmsError = [&](int window) {
    TerrainMap m = noisy;
    make(100.0, 1.5, window)->update(m, m.geometry().full());
    double sum = 0;
    int n = 0;
    for (int iy = 10; iy < 190; ++iy)
      for (int ix = 10; ix < 190; ++ix, ++n) {
        const double e = m.floatLayer(layers::kCSlope)(ix, iy) - 0.1;
        sum += e * e;
      }
    return std::sqrt(sum / n);
  };
  const double centred = rmsError(0), fitted = rmsError(3);
  EXPECT_GT(centred, 0.08);
  EXPECT_LT(fitted, 0.03);
  EXPECT_GT(centred / fitted, 5.0);
}

// Against an independent least-squares fit (Eigen's QR) of h = a + b x + c y over the known
// cells of each window, on a rough surface with holes: interior, border and hole cells alike.
TEST_F(SlopeCostTest, ThePlaneFitMatchesALeastSquaresReferenceEverywhere) {
  const int k = 2, n = 48;
  TerrainMap m = terrain(0.1, n, [](double x, double y) {
    return 0.3 * std::sin(3.0 * x) * std::cos(2.0 * y) + 0.05 * std::sin(37.0 * x * y);
  });
  auto& h = m.floatLayer(layers::kElevation);
  for (int i = 0; i < n; ++i) h((7 * i + 3) % n, (11 * i + 5) % n) = kUnknown;
  const FloatLayer heights = h;
  make(100.0, 1.5, k)->update(m, m.geometry().full());
  const auto& c = m.floatLayer(layers::kCSlope);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      if (std::isnan(heights(ix, iy))) continue;
      std::vector<Eigen::Vector3d> rows;
      std::vector<double> z;
      for (int dy = -k; dy <= k; ++dy)
        for (int dx = -k; dx <= k; ++dx) {
          const int x = ix + dx, y = iy + dy;
          if (x < 0 || y < 0 || x >= n || y >= n || std::isnan(heights(x, y))) continue;
          rows.push_back({1.0, dx * 0.1, dy * 0.1});
          z.push_back(heights(x, y));
        }
      Eigen::MatrixXd A(rows.size(), 3);
      Eigen::VectorXd b(rows.size());
      for (std::size_t i = 0; i < rows.size(); ++i) A.row(i) = rows[i], b(i) = z[i];
      const Eigen::Vector3d plane = A.colPivHouseholderQr().solve(b);
      ASSERT_NEAR(c(ix, iy), std::hypot(plane(1), plane(2)), 2e-4) << ix << ", " << iy;
    }
}

}  // namespace
}  // namespace tp
