#include "tp/io/crs.hpp"

#include <ogr_spatialref.h>

#include "gdal_support.hpp"
#include "tp/diagnostics.hpp"

namespace tp {

namespace {

// Parses WKT (or anything OGR reads); false when it cannot.
bool parse(const std::string& text, OGRSpatialReference& srs) {
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs.SetFromUserInput(text.c_str()) == OGRERR_NONE;
}

}  // namespace

std::string crsWktFromUserInput(const std::string& definition) {
  gdal::QuietErrors quiet;
  OGRSpatialReference srs;
  if (!parse(definition, srs))
    throw InputError("unknown coordinate reference system '" + definition +
                     "': " + gdal::lastError("not recognised"));
  char* wkt = nullptr;
  const char* const options[] = {"FORMAT=WKT2_2019", nullptr};
  srs.exportToWkt(&wkt, options);
  std::string out = wkt ? wkt : "";
  CPLFree(wkt);
  return out;
}

bool sameCrs(const std::string& wkt_a, const std::string& wkt_b) {
  if (wkt_a.empty() || wkt_b.empty()) return wkt_a.empty() && wkt_b.empty();
  if (wkt_a == wkt_b) return true;
  gdal::QuietErrors quiet;
  OGRSpatialReference a, b;
  if (!parse(wkt_a, a) || !parse(wkt_b, b)) return false;
  return a.IsSame(&b) != 0;
}

double crsLinearUnitMetres(const std::string& definition) {
  gdal::QuietErrors quiet;
  OGRSpatialReference srs;
  const std::string shown = definition.size() > 80 ? definition.substr(0, 77) + "..." : definition;
  if (!parse(definition, srs))
    throw InputError("unknown coordinate reference system '" + shown +
                     "': " + gdal::lastError("not recognised"));
  if (srs.IsGeographic() || !srs.IsProjected())
    throw InputError("coordinate reference system '" + shown +
                     "' is not projected: its coordinates are no lengths");
  return srs.GetLinearUnits();
}

bool isGeographicCrs(const std::string& wkt) {
  if (wkt.empty()) return false;
  gdal::QuietErrors quiet;
  OGRSpatialReference srs;
  return parse(wkt, srs) && srs.IsGeographic();
}

}  // namespace tp
