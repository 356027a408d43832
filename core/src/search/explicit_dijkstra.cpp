#include "explicit_dijkstra.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <limits>

namespace tp::search::detail {

ShortestPaths explicitDijkstra(std::size_t vertices, const std::vector<WeightedEdge>& edges,
                               std::size_t source) {
  using Graph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                            boost::property<boost::edge_weight_t, double>>;
  Graph graph(vertices);
  for (const WeightedEdge& e : edges) boost::add_edge(e.from, e.to, e.weight, graph);
  ShortestPaths out;
  out.distance.assign(vertices, std::numeric_limits<double>::infinity());
  out.predecessor.resize(vertices);
  boost::dijkstra_shortest_paths(graph, source,
                                 boost::predecessor_map(out.predecessor.data())
                                     .distance_map(out.distance.data())
                                     .distance_inf(std::numeric_limits<double>::infinity()));
  return out;
}

}  // namespace tp::search::detail
