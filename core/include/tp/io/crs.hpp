#pragma once

#include <string>

namespace tp {

// Coordinate reference systems are kept as WKT strings (TerrainMap::crsWkt); "" is a local
// metric frame. These helpers let callers compare and create them without including GDAL.

// WKT (WKT2_2019) of "EPSG:32611", a PROJ string or any other OGR-readable definition.
// Throws InputError naming the definition.
std::string crsWktFromUserInput(const std::string& definition);

// True when both describe the same CRS (ignoring WKT spelling) or both are "".
bool sameCrs(const std::string& wkt_a, const std::string& wkt_b);

// True for a CRS whose units are angles (lat/lon): such a grid has no metric cell size.
bool isGeographicCrs(const std::string& wkt);

// Metres per unit of a projected CRS's axes ("EPSG:2949" -> 1, a CRS in international feet
// -> 0.3048). Throws InputError naming the definition when OGR cannot read it or when its
// coordinates are angles.
double crsLinearUnitMetres(const std::string& definition);

}  // namespace tp
