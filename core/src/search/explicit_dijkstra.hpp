#pragma once

#include <cstddef>
#include <vector>

namespace tp::search::detail {

struct WeightedEdge {
  std::size_t from;
  std::size_t to;
  double weight;
};

struct ShortestPaths {
  std::vector<double> distance;          // +inf where unreachable
  std::vector<std::size_t> predecessor;  // itself for the source and the unreachable
};

// Boost.Graph's dijkstra_shortest_paths on an explicit graph of `vertices` vertices.
ShortestPaths explicitDijkstra(std::size_t vertices, const std::vector<WeightedEdge>& edges,
                               std::size_t source);

}  // namespace tp::search::detail
