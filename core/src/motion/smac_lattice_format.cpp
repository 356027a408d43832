// Nav2 Smac Planner's lattice primitive file (nav2_smac_planner/lattice_primitives/README.md):
// lattice_metadata plus, per primitive, its start/end heading indices, one arc and straight
// lengths, and poses after the start.
#include <cmath>
#include <sstream>

#include "json_fields.hpp"
#include "lattice_formats.hpp"
#include "tp/motion/angle.hpp"
#include "tp/motion/primitive_sampler.hpp"
#include "tp/motion/single_turn.hpp"

namespace tp::lattice_formats {

namespace {

using namespace motion_json;

// Smac files give poses with 5 decimals: an end this close to a lattice point is on it.
constexpr double kPoseSlack = 1e-4;
// Recorded radius and lengths must match the rebuilt arc to this (m), for the same reason.
constexpr double kLengthSlack = 1e-3;
// Poses written every at most this many metres (the spacing of Smac's 5 cm sample files).
constexpr double kPoseStep = 0.05;

std::string at(std::size_t i) { return "primitives[" + std::to_string(i) + "]"; }

struct SmacShape {
  bool left = true;
  double radius = 0.0, arc = 0.0, straight = 0.0;
  int arcs = 0;
};

SmacShape shapeOf(const Primitive& motion) {
  SmacShape s;
  for (const auto& seg : motion.segments) {
    if (seg.type == 'S') {
      s.straight += std::abs(seg.length);
      continue;
    }
    ++s.arcs;
    s.left = seg.curvature > 0;
    s.radius = 1.0 / std::abs(seg.curvature);
    s.arc += std::abs(seg.length);
  }
  return s;
}

ordered_json posesOf(const Primitive& motion) {
  ordered_json poses = ordered_json::array();
  const Path samples = samplePrimitive(motion, kPoseStep);
  for (std::size_t i = 1; i < samples.size(); ++i) {  // Smac leaves the start pose out
    const Pose2& p = samples[i].pose;
    poses.push_back({p.x, p.y, motion::mod2Pi(p.yaw, 0.0)});
  }
  return poses;
}

// A Smac primitive, rebuilt exactly; `skip` says why one cannot be used instead.
struct ReadPrimitive {
  std::optional<LatticePrimitive> primitive;
  std::string skip;
};

std::string near(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

ReadPrimitive readSmacPrimitive(const json& j, const std::vector<double>& headings, double res,
                                const std::string& source, const std::string& path) {
  const int n = int(headings.size());
  const long long id = integer(j, "trajectory_id", source, path);
  auto index = [&](const char* key) {
    const long long h = integer(j, key, source, path);
    if (h < 0 || h >= n)
      fail(source, child(path, key),
           std::to_string(h) + " is not a heading index; allowed [0, " + std::to_string(n - 1) +
               "]");
    return int(h);
  };
  const int start = index("start_angle_index"), end = index("end_angle_index");
  const bool left = boolean(j, "left_turn", source, path);
  const double radius = number(j, "trajectory_radius", source, path);
  const double length = number(j, "trajectory_length", source, path);
  const double arc = number(j, "arc_length", source, path);
  const double straight = number(j, "straight_length", source, path);
  const json& poses = array(j, "poses", source, path);
  if (poses.empty()) fail(source, child(path, "poses"), "a primitive needs at least one pose");
  const json& last = poses.back();
  if (!last.is_array() || last.size() != 3 || !last[0].is_number() || !last[1].is_number())
    fail(source, child(path, "poses"), "each pose must be [x, y, yaw], got " + shown(last));
  if (!(length > 0.0)) return {std::nullopt, "in-place rotation"};
  const double x = last[0].get<double>(), y = last[1].get<double>();
  const int dx = int(std::lround(x / res)), dy = int(std::lround(y / res));
  if (std::hypot(x - dx * res, y - dy * res) > kPoseSlack)
    fail(source, path,
         "trajectory " + std::to_string(id) + " ends at (" + near(x) + ", " + near(y) +
             ") m, not on the " + near(res) + " m grid");
  const auto turn = singleTurn(headings[start], headings[end], dx * res, dy * res);
  if (!turn) {
    if (start == end) return {std::nullopt, "sideways motion"};
    fail(source, path,
         "trajectory " + std::to_string(id) + " has no single-arc shape from heading " +
             std::to_string(start) + " to heading " + std::to_string(end) + " ending at (" +
             near(x) + ", " + near(y) + ") m");
  }
  const bool arc_matches = std::abs(turn->radius - radius) <= kLengthSlack &&
                           std::abs(turn->arc - arc) <= kLengthSlack &&
                           std::abs(turn->before + turn->after - straight) <= kLengthSlack &&
                           (turn->radius == 0.0 || turn->left == left);
  if (!arc_matches)
    fail(source, path,
         "trajectory " + std::to_string(id) + " records radius " + near(radius) + " m, arc " +
             near(arc) + " m, straight " + near(straight) +
             " m, but the arc tangent to its start and end headings has radius " +
             near(turn->radius) + " m, arc " + near(turn->arc) + " m, straight " +
             near(turn->before + turn->after) + " m");
  LatticePrimitive p;
  p.id = int(id);
  p.start_heading = start;
  p.end_heading = end;
  p.dx = dx;
  p.dy = dy;
  p.motion = toPrimitive(*turn, headings[start]);
  return {p, ""};
}

}  // namespace

bool isSmac(const json& j) { return j.is_object() && j.contains("lattice_metadata"); }

ordered_json toSmac(const StateLattice& lattice) {
  ordered_json primitives = ordered_json::array();
  for (const auto& p : lattice.primitives()) {
    if (p.reverse()) continue;
    const SmacShape s = shapeOf(p.motion);
    if (s.arcs > 1)
      throw InputError("lattice primitive " + std::to_string(p.id) + " has " +
                       std::to_string(s.arcs) + " arcs; Smac's format holds one arc and straights");
    primitives.push_back({{"trajectory_id", primitives.size()},
                          {"start_angle_index", p.start_heading},
                          {"end_angle_index", p.end_heading},
                          {"left_turn", s.left},
                          {"trajectory_radius", s.radius},
                          {"trajectory_length", p.length()},
                          {"arc_length", s.arc},
                          {"straight_length", s.straight},
                          {"poses", posesOf(p.motion)}});
  }
  // Smac's planner reverses "ackermann" primitives itself; "diff" would promise in-place
  // rotations that a curvature-bounded lattice does not have.
  const ordered_json metadata = {{"motion_model", "ackermann"},
                                 {"turning_radius", lattice.minTurningRadius()},
                                 {"grid_resolution", lattice.resolution()},
                                 {"num_of_headings", lattice.headings().size()},
                                 {"heading_angles", lattice.headings().angles()},
                                 {"number_of_trajectories", primitives.size()}};
  return {{"version", 1.0}, {"lattice_metadata", metadata}, {"primitives", primitives}};
}

LatticeFile fromSmac(const json& j, const std::string& source) {
  LatticeFile f;
  f.source = source;
  f.format = LatticeFileFormat::smac;
  const json& meta = member(j, "lattice_metadata", source, "");
  const std::string mpath = "lattice_metadata";
  f.generator = string(meta, "motion_model", source, mpath);
  f.turning_radius_m = number(meta, "turning_radius", source, mpath);
  f.resolution_m = number(meta, "grid_resolution", source, mpath);
  if (!(f.resolution_m > 0.0) || !std::isfinite(f.resolution_m))
    fail(source, mpath + ".grid_resolution",
         near(f.resolution_m) + " m is not allowed; it must be > 0 m");
  const long long count = integer(meta, "num_of_headings", source, mpath);
  const json& angles = array(meta, "heading_angles", source, mpath);
  if (count < 0 || std::size_t(count) != angles.size())
    fail(source, mpath,
         "num_of_headings is " + std::to_string(count) + " but heading_angles lists " +
             std::to_string(angles.size()));
  for (std::size_t i = 0; i < angles.size(); ++i) {
    if (!angles[i].is_number())
      fail(source, mpath + ".heading_angles[" + std::to_string(i) + "]",
           "expected a number, got " + shown(angles[i]));
    f.heading_angles.push_back(angles[i].get<double>());
  }
  const json& prims = array(j, "primitives", source, "");
  const long long declared = integer(meta, "number_of_trajectories", source, mpath);
  if (declared < 0 || std::size_t(declared) != prims.size())
    fail(source, mpath,
         "number_of_trajectories is " + std::to_string(declared) + " but the file has " +
             std::to_string(prims.size()) + " primitives");
  std::size_t rotations = 0, slides = 0;
  for (std::size_t i = 0; i < prims.size(); ++i) {
    ReadPrimitive r = readSmacPrimitive(prims[i], f.heading_angles, f.resolution_m, source, at(i));
    if (r.primitive)
      f.primitives.push_back(std::move(*r.primitive));
    else if (r.skip == "in-place rotation")
      ++rotations;
    else
      ++slides;
  }
  if (rotations)
    f.notes.push_back(
        source + ": skipped " + std::to_string(rotations) +
        " in-place rotations (length 0): a lattice bounded by a turning radius cannot drive them");
  if (slides)
    f.notes.push_back(source + ": skipped " + std::to_string(slides) +
                      " sideways motions (omni): they do not move along the heading");
  return f;
}

}  // namespace tp::lattice_formats
