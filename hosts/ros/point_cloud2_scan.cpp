#include "point_cloud2_scan.hpp"

#include <cmath>
#include <cstring>
#include <optional>

#include "tp/diagnostics.hpp"

namespace tp::ros1 {

namespace {

constexpr std::uint64_t kMaxPoints = 100'000'000;

struct Field {
  std::uint32_t offset = 0;
  bool f64 = false;
};

Field fieldOf(const sensor_msgs::PointCloud2& msg, const char* name, const std::string& where) {
  std::optional<Field> found;
  for (const sensor_msgs::PointField& f : msg.fields) {
    if (f.name != name) continue;
    if (f.datatype != sensor_msgs::PointField::FLOAT32 &&
        f.datatype != sensor_msgs::PointField::FLOAT64)
      throw InputError(where + ": field " + name + " has datatype " + std::to_string(f.datatype) +
                       "; FLOAT32 (7) or FLOAT64 (8) is read");
    if (f.count != 1)
      throw InputError(where + ": field " + name + " has count " + std::to_string(f.count) +
                       "; 1 is read");
    const bool f64 = f.datatype == sensor_msgs::PointField::FLOAT64;
    if (std::uint64_t(f.offset) + (f64 ? 8 : 4) > msg.point_step)
      throw InputError(where + ": field " + name + " at offset " + std::to_string(f.offset) +
                       " ends past point_step " + std::to_string(msg.point_step));
    found = Field{f.offset, f64};
  }
  if (!found) throw InputError(where + ": the cloud has no field " + name);
  return *found;
}

double read(const std::uint8_t* p, const Field& f) {
  if (f.f64) {
    double v;
    std::memcpy(&v, p + f.offset, sizeof v);
    return v;
  }
  float v;
  std::memcpy(&v, p + f.offset, sizeof v);
  return v;
}

void checkLayout(const sensor_msgs::PointCloud2& msg, const std::string& where) {
  if (msg.is_bigendian) throw InputError(where + ": a big-endian cloud is not read");
  const std::uint64_t points = std::uint64_t(msg.width) * msg.height;
  if (points > kMaxPoints)
    throw InputError(where + ": " + std::to_string(msg.width) + " x " + std::to_string(msg.height) +
                     " points; at most 10^8 are read");
  if (points == 0) return;
  if (std::uint64_t(msg.width) * msg.point_step > msg.row_step)
    throw InputError(where + ": width " + std::to_string(msg.width) + " x point_step " +
                     std::to_string(msg.point_step) + " is more than row_step " +
                     std::to_string(msg.row_step));
  const std::uint64_t need =
      std::uint64_t(msg.height - 1) * msg.row_step + std::uint64_t(msg.width) * msg.point_step;
  if (msg.data.size() < need)
    throw InputError(where + ": " + std::to_string(msg.data.size()) + " bytes of data for " +
                     std::to_string(points) + " points that need " + std::to_string(need));
}

}  // namespace

rgator::CloudLoad cloudFromPointCloud2(const sensor_msgs::PointCloud2& msg,
                                       const std::string& where) {
  checkLayout(msg, where);
  const Field fx = fieldOf(msg, "x", where), fy = fieldOf(msg, "y", where),
              fz = fieldOf(msg, "z", where);
  rgator::CloudLoad out;
  out.scan.cloud.reserve(std::size_t(msg.width) * msg.height);
  for (std::uint32_t row = 0; row < msg.height; ++row) {
    const std::uint8_t* base = msg.data.data() + std::size_t(row) * msg.row_step;
    for (std::uint32_t i = 0; i < msg.width; ++i) {
      const std::uint8_t* p = base + std::size_t(i) * msg.point_step;
      const double x = read(p, fx), y = read(p, fy), z = read(p, fz);
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
        ++out.non_finite;
        continue;
      }
      out.scan.cloud.push_back(pcl::PointXYZ(float(x), float(y), float(z)));
    }
  }
  out.scan.cloud.width = std::uint32_t(out.scan.cloud.size());
  out.scan.cloud.height = 1;
  out.scan.cloud.is_dense = true;
  return out;
}

sensor_msgs::PointCloud2 pointCloud2From(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  sensor_msgs::PointCloud2 msg;
  msg.height = 1;
  msg.width = std::uint32_t(cloud.size());
  const char* names[] = {"x", "y", "z"};
  for (std::uint32_t i = 0; i < 3; ++i) {
    sensor_msgs::PointField f;
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    msg.fields.push_back(f);
  }
  msg.is_bigendian = false;
  msg.point_step = 12;
  msg.row_step = msg.point_step * msg.width;
  msg.is_dense = true;
  msg.data.resize(msg.row_step);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float xyz[3] = {cloud[i].x, cloud[i].y, cloud[i].z};
    std::memcpy(msg.data.data() + 12 * i, xyz, sizeof xyz);
  }
  return msg;
}

}  // namespace tp::ros1
