#include "colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tp::hosts {

namespace {

// viridis at t = k / 16, k = 0..16 (matplotlib's _viridis_data, CC0).
constexpr std::array<Rgb, 17> kViridis{{
    {0.267, 0.005, 0.329},
    {0.282, 0.095, 0.417},
    {0.279, 0.175, 0.483},
    {0.259, 0.252, 0.525},
    {0.230, 0.322, 0.546},
    {0.199, 0.388, 0.555},
    {0.173, 0.449, 0.558},
    {0.149, 0.508, 0.557},
    {0.128, 0.567, 0.551},
    {0.120, 0.622, 0.535},
    {0.154, 0.680, 0.504},
    {0.239, 0.736, 0.456},
    {0.361, 0.786, 0.388},
    {0.506, 0.829, 0.300},
    {0.668, 0.862, 0.196},
    {0.835, 0.886, 0.103},
    {0.993, 0.906, 0.144},
}};

constexpr std::array<Rgb, 14> kCategories{{
    {0.267, 0.467, 0.667},
    {0.933, 0.400, 0.467},
    {0.133, 0.533, 0.200},
    {0.800, 0.733, 0.267},
    {0.400, 0.800, 0.933},
    {0.667, 0.200, 0.467},
    {0.200, 0.133, 0.533},
    {0.267, 0.667, 0.600},
    {0.600, 0.600, 0.200},
    {0.867, 0.800, 0.467},
    {0.533, 0.133, 0.333},
    {0.067, 0.467, 0.200},
    {0.800, 0.400, 0.467},
    {0.667, 0.267, 0.600},
}};

}  // namespace

Rgb viridis(double t) {
  if (!(t > 0.0)) return kViridis.front();  // also NaN: callers colour unknown cells themselves
  if (t >= 1.0) return kViridis.back();
  const double x = t * (kViridis.size() - 1);
  const std::size_t i = std::size_t(x);
  const double f = x - double(i);
  const Rgb& a = kViridis[i];
  const Rgb& b = kViridis[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

Rgb categoryColour(int index) {
  const int n = int(kCategories.size());
  return kCategories[std::size_t(((index % n) + n) % n)];
}

}  // namespace tp::hosts
