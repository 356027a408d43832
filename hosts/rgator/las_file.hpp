#pragma once

#include <Eigen/Geometry>

#include <filesystem>

#include "cloud_file.hpp"

namespace tp::rgator {

// Reads an uncompressed ASPRS LAS file, versions 1.0 to 1.4, point data formats 0 to 10 (x, y
// and z of every record; the other attributes are ignored). Coordinates become metres by the
// units of the file's own CRS (GeoTIFF keys or the WKT record; none: taken as metres, and
// CloudFile::units says which), then go through `to_frame` in double precision, so that
// airborne UTM coordinates keep their millimetres in float.
//
// Written here because no LAS library is packaged for Debian 12 (liblas was dropped, PDAL and
// LASzip are not packaged). LAZ (compressed) files are an InputError that says how to
// decompress them; so is every malformed header, record table or truncated file.
CloudFile readLasFile(const std::filesystem::path& file, const Eigen::Isometry3d& to_frame);

}  // namespace tp::rgator
