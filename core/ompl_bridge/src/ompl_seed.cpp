#include "tp/ompl/ompl_seed.hpp"

#include <ompl/util/RandomNumbers.h>

#include "tp/ompl/ompl_log.hpp"

namespace tp::ompl_bridge {

std::uint32_t omplSeedFor(std::uint64_t run_seed) {
  // splitmix64: neighbouring run seeds give unrelated OMPL seeds.
  std::uint64_t z = run_seed + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  const auto s = std::uint32_t(z);
  return s == 0 ? 1u : s;
}

void seedOmpl(std::uint64_t run_seed) {
  const ScopedOmplLogLevel quiet(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(omplSeedFor(run_seed));
}

}  // namespace tp::ompl_bridge
