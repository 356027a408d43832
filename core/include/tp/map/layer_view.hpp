#pragma once

#include "tp/map/layer.hpp"

namespace tp {

// A window onto a region of a layer, without copying it (grid_map's per-filter copies are what
// this avoids). Indices are relative to the region's lower-left cell.
template <class T>
class LayerView {
 public:
  LayerView(Layer<T>& layer, CellRegion region) : layer_(&layer), region_(region) {}

  const CellRegion& region() const { return region_; }
  int width() const { return region_.width(); }
  int height() const { return region_.height(); }
  T& operator()(int dx, int dy) const { return (*layer_)(region_.ix0 + dx, region_.iy0 + dy); }

  template <class F>
  void forEach(F&& f) const {  // f(CellIndex, T&)
    for (int iy = region_.iy0; iy < region_.iy1; ++iy)
      for (int ix = region_.ix0; ix < region_.ix1; ++ix) f(CellIndex{ix, iy}, (*layer_)(ix, iy));
  }

 private:
  Layer<T>* layer_;
  CellRegion region_;
};

}  // namespace tp
