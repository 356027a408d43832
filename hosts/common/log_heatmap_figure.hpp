#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "plot_parts.hpp"

namespace tp::hosts {

// A value over two logarithmic axes as a heat map (the paper's Fig. 2: soil cost over the
// Bekker moduli k_c and k_phi), with labelled points on top.
struct LogAxis {
  std::string label;
  double lo = 1.0;  // > 0
  double hi = 10.0;
};

// The centre of cell i of n along the axis (cells are equal steps of log10).
double logAxisCentre(const LogAxis& axis, int i, int n);

struct HeatMapPoint {
  double x = 0, y = 0;  // a point off the axes (e.g. k_c = 0 on a log axis) sits on the edge
  double value = 0;     // its own value, the colour of its marker
  std::string label;
};

struct LogHeatMap {
  std::string title;
  std::string subtitle;
  std::string value_label;  // the colour bar's: meaning [unit]
  std::string hatch_label;  // legend entry of the hatched cells; "" = no hatching
  std::string note;         // one line at the bottom
  LogAxis x, y;
  int nx = 0, ny = 0;
  std::vector<double> values;          // nx * ny, row-major from (x.lo, y.lo)
  std::vector<unsigned char> hatched;  // empty, or nx * ny with 1 = hatched
  ValueRange range;
  std::vector<HeatMapPoint> points;
};

inline constexpr PixelSize kLogHeatMapSize{980, 780};
// The plot area; a grid of this many cells draws one pixel per cell.
inline constexpr PixelSize kLogHeatMapPlotSize{640, 560};

void writeLogHeatMap(const LogHeatMap& map, const std::filesystem::path& file);

}  // namespace tp::hosts
