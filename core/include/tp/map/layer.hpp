#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "tp/map/grid_geometry.hpp"

namespace tp {

// One named raster over a TerrainMap's geometry, row-major from the south-west cell
// (index = iy * nx + ix). Float layers use NaN for unknown; label layers use kUnknownLabel.
template <class T>
class Layer {
 public:
  Layer() = default;
  Layer(int nx, int ny, T fill) : nx_(nx), ny_(ny), data_(std::size_t(nx) * ny, fill) {}

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  T& operator()(int ix, int iy) { return data_[std::size_t(iy) * nx_ + ix]; }
  const T& operator()(int ix, int iy) const { return data_[std::size_t(iy) * nx_ + ix]; }
  T& operator[](CellIndex c) { return (*this)(c.ix, c.iy); }
  const T& operator[](CellIndex c) const { return (*this)(c.ix, c.iy); }
  T* row(int iy) { return data_.data() + std::size_t(iy) * nx_; }
  const T* row(int iy) const { return data_.data() + std::size_t(iy) * nx_; }
  std::vector<T>& data() { return data_; }
  const std::vector<T>& data() const { return data_; }
  void fill(T v) { std::fill(data_.begin(), data_.end(), v); }

 private:
  int nx_ = 0;
  int ny_ = 0;
  std::vector<T> data_;
};

using FloatLayer = Layer<float>;

inline constexpr std::int32_t kUnknownLabel = -1;
inline constexpr float kUnknown = std::numeric_limits<float>::quiet_NaN();

// Integer class labels (soil types) with the legend that names each value.
class LabelLayer : public Layer<std::int32_t> {
 public:
  LabelLayer() = default;
  LabelLayer(int nx, int ny) : Layer<std::int32_t>(nx, ny, kUnknownLabel) {}
  // legend[v] names label value v.
  std::vector<std::string> legend;
};

}  // namespace tp
