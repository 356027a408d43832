#pragma once

#include <random>

#include "tp/random/portable_draws.hpp"

namespace tp::sim {

// Uniform and standard normal variates taken from the raw 64-bit output of a mt19937_64, so that
// a seed gives the same numbers wherever the standard library differs (std::*_distribution is
// implementation-defined). Normals use the ziggurat method (Marsaglia and Tsang 2000, in
// Doornik's 2005 form with 128 layers): one generator call and a multiply for 97% of draws
// (1.04 calls per normal on average). The LiDAR emulator draws one per point; with Box-Muller's
// log, sqrt and sin/cos the range noise took a fifth of a scan's time, now a twentieth.
class GaussianDraws {
 public:
  explicit GaussianDraws(std::mt19937_64& rng) : rng_(rng) {}

  // [0, 1) with 53 random bits.
  double uniform() { return unitDraw(rng_); }
  double normal();

 private:
  double tail(bool negative);

  std::mt19937_64& rng_;
};

}  // namespace tp::sim
