#pragma once

#include <utility>
#include <vector>

namespace tp {

// Nodes and weights of the m-point Gauss-Legendre rule on [-1, 1] (Newton on P_m), exact for
// polynomials of degree 2m - 1.
std::pair<std::vector<double>, std::vector<double>> gaussLegendre(int m);

}  // namespace tp
