// TerrainPlanner's own lattice file: exact segments, so a lattice round-trips bit for bit.
#include <cmath>

#include "json_fields.hpp"
#include "lattice_formats.hpp"

namespace tp::lattice_formats {

namespace {

using namespace motion_json;

ordered_json segmentJson(const PrimitiveSegment& s) {
  return {{"type", std::string(1, s.type)}, {"curvature", s.curvature}, {"length", s.length}};
}

PrimitiveSegment readSegment(const json& j, const std::string& source, const std::string& path) {
  const std::string type = string(j, "type", source, path);
  if (type != "L" && type != "S" && type != "R")
    fail(source, path + ".type", "'" + type + "' is not a segment type; one of L, S, R");
  const double curvature = number(j, "curvature", source, path);
  const double length = number(j, "length", source, path);
  if (!(length > 0.0))
    fail(source, path + ".length",
         std::to_string(length) +
             " m is not allowed; lattice files hold forward primitives "
             "(length > 0 m), reverse ones are derived when a set that reverses loads them");
  const bool consistent = type == "S"   ? curvature == 0.0
                          : type == "L" ? curvature > 0.0
                                        : curvature < 0.0;
  if (!consistent)
    fail(source, path,
         "a " + type + " segment cannot have curvature " + std::to_string(curvature) +
             " 1/m (L > 0, S = 0, R < 0)");
  return {type[0], curvature, length};
}

int headingIndex(const json& j, const char* key, int count, const std::string& source,
                 const std::string& path) {
  const long long h = integer(j, key, source, path);
  if (h < 0 || h >= count)
    fail(source, child(path, key),
         std::to_string(h) + " is not a heading index; allowed [0, " + std::to_string(count - 1) +
             "]");
  return int(h);
}

int cellStep(const json& j, const char* key, const std::string& source, const std::string& path) {
  const long long v = integer(j, key, source, path);
  if (std::llabs(v) > 100000)
    fail(source, child(path, key),
         std::to_string(v) + " cells is not allowed; allowed [-100000, 100000]");
  return int(v);
}

LatticePrimitive readPrimitive(const json& j, const std::vector<double>& headings,
                               const std::string& source, const std::string& path) {
  LatticePrimitive p;
  p.id = int(integer(j, "id", source, path));
  const int n = int(headings.size());
  p.start_heading = headingIndex(j, "start_heading", n, source, path);
  p.end_heading = headingIndex(j, "end_heading", n, source, path);
  p.dx = cellStep(j, "dx", source, path);
  p.dy = cellStep(j, "dy", source, path);
  p.motion.start = {0.0, 0.0, headings[p.start_heading]};
  const json& segs = array(j, "segments", source, path);
  if (segs.empty()) fail(source, path + ".segments", "a primitive needs at least one segment");
  for (std::size_t i = 0; i < segs.size(); ++i) {
    p.motion.segments.push_back(
        readSegment(segs[i], source, path + ".segments[" + std::to_string(i) + "]"));
    p.motion.word += p.motion.segments.back().type;
  }
  return p;
}

double positive(const json& j, const char* key, const std::string& source) {
  const double v = number(j, key, source, "");
  if (!(v > 0.0) || !std::isfinite(v))
    fail(source, key, std::to_string(v) + " m is not allowed; it must be > 0 m");
  return v;
}

}  // namespace

bool isNative(const json& j) {
  return j.is_object() && j.contains("format") && j["format"] == kNativeFormatName;
}

ordered_json toNative(const StateLattice& lattice, const std::string& generator) {
  ordered_json primitives = ordered_json::array();
  for (const auto& p : lattice.primitives()) {
    if (p.reverse()) continue;
    ordered_json segs = ordered_json::array();
    for (const auto& s : p.motion.segments) segs.push_back(segmentJson(s));
    primitives.push_back({{"id", primitives.size()},
                          {"start_heading", p.start_heading},
                          {"end_heading", p.end_heading},
                          {"dx", p.dx},
                          {"dy", p.dy},
                          {"word", p.motion.word},
                          {"segments", segs}});
  }
  return {{"format", kNativeFormatName},
          {"version", kNativeVersion},
          {"primitive_set", generator},
          {"turning_radius_m", lattice.minTurningRadius()},
          {"resolution_m", lattice.resolution()},
          {"heading_angles_rad", lattice.headings().angles()},
          {"primitives", primitives}};
}

LatticeFile fromNative(const json& j, const std::string& source) {
  LatticeFile f;
  f.source = source;
  f.format = LatticeFileFormat::native;
  const long long version = integer(j, "version", source, "");
  if (version != kNativeVersion)
    fail(source, "version",
         "version " + std::to_string(version) + " is not supported; this build reads version " +
             std::to_string(kNativeVersion));
  f.generator = string(j, "primitive_set", source, "");
  f.resolution_m = positive(j, "resolution_m", source);
  f.turning_radius_m = positive(j, "turning_radius_m", source);
  const json& angles = array(j, "heading_angles_rad", source, "");
  for (std::size_t i = 0; i < angles.size(); ++i) {
    if (!angles[i].is_number())
      fail(source, "heading_angles_rad[" + std::to_string(i) + "]",
           "expected a number, got " + shown(angles[i]));
    f.heading_angles.push_back(angles[i].get<double>());
  }
  const json& prims = array(j, "primitives", source, "");
  for (std::size_t i = 0; i < prims.size(); ++i)
    f.primitives.push_back(
        readPrimitive(prims[i], f.heading_angles, source, "primitives[" + std::to_string(i) + "]"));
  return f;
}

}  // namespace tp::lattice_formats
