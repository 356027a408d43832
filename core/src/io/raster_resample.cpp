#include "tp/io/raster_resample.hpp"

#include <cmath>

#include "gdal_support.hpp"
#include "tp/diagnostics.hpp"

namespace tp {

namespace {

constexpr Resampling kAll[] = {Resampling::nearest, Resampling::bilinear, Resampling::cubic,
                               Resampling::average};

void requireSize(int nx, int ny, const GridGeometry& g, const char* what) {
  if (nx != g.nx() || ny != g.ny())
    throw std::logic_error(std::string(what) + ": layer size does not match its geometry");
}

// Puts a layer into an in-memory GDAL raster (north first) so that GDAL can warp it.
template <class T>
gdal::DatasetPtr toMemory(const Layer<T>& src, const GridGeometry& from, T unknown) {
  gdal::DatasetPtr ds = gdal::memoryDataset(from, 1, GDT_Float64);
  std::vector<double> rows(from.cellCount());
  for (int iy = 0; iy < from.ny(); ++iy) {
    const T* in = src.row(from.ny() - 1 - iy);
    double* out = rows.data() + std::size_t(iy) * from.nx();
    for (int ix = 0; ix < from.nx(); ++ix)
      out[ix] = in[ix] == unknown ? std::nan("") : double(in[ix]);
  }
  if (ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, from.nx(), from.ny(), rows.data(), from.nx(),
                                     from.ny(), GDT_Float64, 0, 0, nullptr) != CE_None)
    throw InputError("cannot copy a layer for resampling: " + gdal::lastError());
  return ds;
}

}  // namespace

const char* toString(Resampling r) {
  switch (r) {
    case Resampling::nearest:
      return "nearest";
    case Resampling::bilinear:
      return "bilinear";
    case Resampling::cubic:
      return "cubic";
    case Resampling::average:
      return "average";
  }
  return "?";
}

std::vector<std::string> resamplingNames() {
  std::vector<std::string> names;
  for (Resampling r : kAll) names.emplace_back(toString(r));
  return names;
}

Resampling parseResampling(const std::string& name) {
  for (Resampling r : kAll)
    if (name == toString(r)) return r;
  throw InputError("unknown resampling '" + name + "' (known: nearest, bilinear, cubic, average)");
}

FloatLayer resampleLayer(const FloatLayer& src, const GridGeometry& from, const GridGeometry& to,
                         Resampling how) {
  requireSize(src.nx(), src.ny(), from, "resampleLayer");
  gdal::QuietErrors quiet;
  // NaN != NaN, so the `unknown` test never fires for floats; NaN stays NaN by itself.
  gdal::DatasetPtr mem = toMemory(src, from, std::nanf(""));
  std::vector<double> rows =
      gdal::warpBand(*mem, 1, gdal::geoTransformOf(from), std::nan(""), to, how, "<layer>");
  FloatLayer out(to.nx(), to.ny(), kUnknown);
  gdal::flipRowsInto(rows, to.nx(), to.ny(), out.data().data());
  return out;
}

LabelLayer resampleLabels(const LabelLayer& src, const GridGeometry& from, const GridGeometry& to) {
  requireSize(src.nx(), src.ny(), from, "resampleLabels");
  gdal::QuietErrors quiet;
  gdal::DatasetPtr mem = toMemory<std::int32_t>(src, from, kUnknownLabel);
  std::vector<double> rows = gdal::warpBand(*mem, 1, gdal::geoTransformOf(from), std::nan(""), to,
                                            Resampling::nearest, "<labels>");
  LabelLayer out(to.nx(), to.ny());
  out.legend = src.legend;
  for (double& v : rows)
    if (std::isnan(v)) v = kUnknownLabel;
  gdal::flipRowsInto(rows, to.nx(), to.ny(), out.data().data());
  return out;
}

}  // namespace tp
