#include "gaussian_draws.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace tp::sim {
namespace {

double normalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(GaussianDraws, NormalsHaveUnitMomentsAndUniformsStayInTheUnitInterval) {
  std::mt19937_64 rng(17);
  GaussianDraws draws(rng);
  const int n = 200000;
  double m1 = 0, m2 = 0, m4 = 0, u_sum = 0;
  int beyond_2sd = 0;
  for (int i = 0; i < n; ++i) {
    const double x = draws.normal();
    m1 += x;
    m2 += x * x;
    m4 += x * x * x * x;
    beyond_2sd += std::abs(x) > 2.0;
    const double u = draws.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    u_sum += u;
  }
  EXPECT_NEAR(m1 / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(m2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(m4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));  // Var(x^4) = 105 - 9
  EXPECT_NEAR(beyond_2sd / double(n), 0.0455, 0.003);   // 2 * (1 - Phi(2))
  EXPECT_NEAR(u_sum / n, 0.5, 5.0 * std::sqrt(1.0 / 12 / n));
}

// The whole distribution, wedges and tail included: Kolmogorov-Smirnov against Phi, and the
// share beyond the ziggurat's tail start (3.4426), which only the tail sampler produces.
TEST(GaussianDraws, NormalsFollowTheNormalCdfIntoTheTails) {
  std::mt19937_64 rng(23);
  GaussianDraws draws(rng);
  const int n = 400000;
  std::vector<double> x(n);
  for (double& v : x) v = draws.normal();
  std::sort(x.begin(), x.end());
  double d = 0;
  for (int i = 0; i < n; ++i) {
    const double f = normalCdf(x[std::size_t(i)]);
    d = std::max({d, std::abs(f - double(i) / n), std::abs(f - double(i + 1) / n)});
  }
  EXPECT_LT(d, 1.95 / std::sqrt(double(n)));  // the 0.1% critical value
  const double tail = 2 * (1 - normalCdf(3.442619855899));
  const double beyond = double(
      std::count_if(x.begin(), x.end(), [](double v) { return std::abs(v) > 3.442619855899; }));
  EXPECT_NEAR(beyond, n * tail, 5 * std::sqrt(n * tail));
  EXPECT_LT(x.front(), -3.442619855899);
  EXPECT_GT(x.back(), 3.442619855899);
}

TEST(GaussianDraws, TheSameSeedGivesTheSameSequence) {
  std::mt19937_64 a(5), b(5);
  GaussianDraws da(a), db(b);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(da.normal(), db.normal());
    ASSERT_EQ(da.uniform(), db.uniform());
  }
}

}  // namespace
}  // namespace tp::sim
