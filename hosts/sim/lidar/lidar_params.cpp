#include "lidar_params.hpp"

#include <cmath>
#include <functional>
#include <sstream>

#include "tp/diagnostics.hpp"

namespace tp::sim {

namespace {

using Where = std::function<std::string(const char*)>;

std::string number(double v) {
  std::ostringstream out;
  out.precision(15);
  out << v;
  return out.str();
}

[[noreturn]] void fail(const Where& where, const char* name, const std::string& what) {
  throw InputError(where(name) + "lidar." + name + ": " + what);
}

void checkRange(const Where& where, const char* name, double value) {
  const ParamSpec& spec = *LidarParams::schema().find(name);
  const bool ok = std::isfinite(value) && (!spec.min || value >= *spec.min) &&
                  (!spec.max || value <= *spec.max);
  if (!ok) fail(where, name, number(value) + " is outside " + spec.allowedRange());
}

void checkFields(const LidarParams& p, const Where& where) {
  checkRange(where, "channels", p.channels);
  checkRange(where, "vertical_fov_deg", p.vertical_fov_min_deg);
  checkRange(where, "vertical_fov_deg", p.vertical_fov_max_deg);
  checkRange(where, "horizontal_fov_deg", p.horizontal_fov_deg);
  checkRange(where, "horizontal_resolution_deg", p.horizontal_resolution_deg);
  checkRange(where, "min_range_m", p.min_range_m);
  checkRange(where, "max_range_m", p.max_range_m);
  checkRange(where, "rate_hz", p.rate_hz);
  checkRange(where, "range_noise_sd_m", p.range_noise_sd_m);
  checkRange(where, "height_noise_sd_m", p.height_noise_sd_m);
  checkRange(where, "dropout_probability", p.dropout_probability);
  for (int a = 0; a < 3; ++a) checkRange(where, "mount_xyz_m", p.mount_xyz_m[a]);
}

void checkCrossFields(const LidarParams& p, const Where& where) {
  if (p.vertical_fov_min_deg > p.vertical_fov_max_deg)
    fail(where, "vertical_fov_deg",
         "[min, max] = [" + number(p.vertical_fov_min_deg) + ", " + number(p.vertical_fov_max_deg) +
             "] deg must have min <= max");
  if (p.channels > 1 && p.vertical_fov_min_deg == p.vertical_fov_max_deg)
    fail(where, "vertical_fov_deg",
         "min must be < max when channels > 1 (" + std::to_string(p.channels) +
             " channels would coincide)");
  const double steps = p.horizontal_fov_deg / p.horizontal_resolution_deg;
  if (std::abs(steps - std::round(steps)) > 1e-6 * steps)
    fail(where, "horizontal_resolution_deg",
         number(p.horizontal_resolution_deg) + " deg must divide horizontal_fov_deg " +
             number(p.horizontal_fov_deg) + " deg into a whole number of steps (it gives " +
             number(steps) + ")");
  // The largest real spinning LiDARs give ~5e5 points a revolution (128 x 3600); beyond 2^20
  // rays a scan is a typo, and would take seconds and gigabytes per scan.
  constexpr double kMaxRaysPerScan = 1 << 20;
  if (const double rays = double(p.channels) * std::round(steps); rays > kMaxRaysPerScan)
    fail(where, "horizontal_resolution_deg",
         "channels x horizontal_fov_deg / horizontal_resolution_deg = " +
             std::to_string(p.channels) + " x " + number(std::round(steps)) + " = " + number(rays) +
             " rays a scan, beyond the limit of " + number(kMaxRaysPerScan) +
             " (fewer channels or a coarser horizontal_resolution_deg)");
  if (p.min_range_m >= p.max_range_m)
    fail(where, "min_range_m",
         number(p.min_range_m) + " m must be < max_range_m (" + number(p.max_range_m) + " m)");
}

}  // namespace

const ParamSchema& LidarParams::schema() {
  static const LidarParams d;
  static const ParamSchema s{
      integerParam("channels", d.channels, 1, 128, "number of laser channels (rings)"),
      numberListParam("vertical_fov_deg",
                      std::vector<double>{d.vertical_fov_min_deg, d.vertical_fov_max_deg}, "deg", 2,
                      -90.0, 90.0, "[min, max] elevation of the lowest and highest channel"),
      numberParam("horizontal_fov_deg", d.horizontal_fov_deg, "deg", 0.01, 360.0,
                  "horizontal field of view, centred on the sensor's +x"),
      numberParam("horizontal_resolution_deg", d.horizontal_resolution_deg, "deg", 0.01, 10.0,
                  "azimuth step; must divide horizontal_fov_deg"),
      numberParam("min_range_m", d.min_range_m, "m", 0.0, 100.0,
                  "nearer returns are discarded (they still block the ray)"),
      numberParam("max_range_m", d.max_range_m, "m", 0.1, 1000.0, "farthest return"),
      numberParam("rate_hz", d.rate_hz, "Hz", 0.1, 100.0, "scans per second"),
      numberParam("range_noise_sd_m", d.range_noise_sd_m, "m", 0.0, 1.0,
                  "standard deviation of the Gaussian range noise"),
      numberParam("height_noise_sd_m", d.height_noise_sd_m, "m", 0.0, 0.5,
                  "standard deviation of the Gaussian noise on each point's world z"),
      numberParam("dropout_probability", d.dropout_probability, "1", 0.0, 1.0,
                  "probability that a return is lost"),
      numberListParam("mount_xyz_m",
                      std::vector<double>{d.mount_xyz_m.x(), d.mount_xyz_m.y(), d.mount_xyz_m.z()},
                      "m", 3, -10.0, 10.0, "sensor position in the vehicle body frame"),
  };
  return s;
}

LidarParams LidarParams::fromParams(const ParamValues& v) {
  LidarParams p;
  p.channels = int(v.integer("channels"));
  const std::vector<double>& vfov = v.numberList("vertical_fov_deg");
  const std::vector<double>& mount = v.numberList("mount_xyz_m");
  const Where where = [&v](const char* name) {
    const std::string mark = v.where(name).str();
    return mark.empty() ? mark : mark + ": ";
  };
  if (vfov.size() != 2) fail(where, "vertical_fov_deg", "must be [min, max]");
  if (mount.size() != 3) fail(where, "mount_xyz_m", "must be [x, y, z]");
  p.vertical_fov_min_deg = vfov[0];
  p.vertical_fov_max_deg = vfov[1];
  p.horizontal_fov_deg = v.number("horizontal_fov_deg");
  p.horizontal_resolution_deg = v.number("horizontal_resolution_deg");
  p.min_range_m = v.number("min_range_m");
  p.max_range_m = v.number("max_range_m");
  p.rate_hz = v.number("rate_hz");
  p.range_noise_sd_m = v.number("range_noise_sd_m");
  p.height_noise_sd_m = v.number("height_noise_sd_m");
  p.dropout_probability = v.number("dropout_probability");
  p.mount_xyz_m = {mount[0], mount[1], mount[2]};
  checkFields(p, where);
  checkCrossFields(p, where);
  return p;
}

void LidarParams::validate() const {
  const Where nowhere = [](const char*) { return std::string(); };
  checkFields(*this, nowhere);
  checkCrossFields(*this, nowhere);
}

int LidarParams::azimuthSteps() const {
  return int(std::lround(horizontal_fov_deg / horizontal_resolution_deg));
}

}  // namespace tp::sim
