#pragma once

#include <Eigen/Core>
#include <optional>

#include "height_mipmap.hpp"

namespace tp::sim {

// Distance [m] along `direction` (any non-zero length; normalised here) from `origin` (world
// frame) to the first point of the height field within [0, max_range_m], or nullopt.
//
// Surface model: every cell is a flat-topped column filling its square from -inf up to its
// height, so a ray hits either a top (z falls to the height inside the cell) or a vertical side
// (it enters the cell below the height) -- exact for obstacles, which have vertical sides, and
// within one cell of the bilinear surface for smooth ground. Unknown cells and everything off the
// map are empty. An origin inside a column hits at distance 0 (or where the ray enters the map).
//
// Traversal: max-mipmap ray marching (Tevs, Ihrke, Seidel, "Maximum mipmaps for fast, accurate,
// and scalable dynamic height field rendering", I3D 2008). Starting from the top level, a block
// is skipped when the ray's lowest z over the block (at its entry or exit, the ray being straight)
// is above the block's max; otherwise it descends. After a skip it climbs to the coarsest level
// whose block it has newly entered. The answer equals a cell-by-cell walk at level 0.
std::optional<double> castRay(const HeightMipmap& mipmap, const Eigen::Vector3d& origin,
                              const Eigen::Vector3d& direction, double max_range_m);

}  // namespace tp::sim
