#include "las_file.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "tp/diagnostics.hpp"
#include "tp/io/crs.hpp"

// The layout is the ASPRS LAS specification's, 1.0 to 1.4 R15: a public header block, variable
// length records (VLRs), the point records; all little-endian.
static_assert(std::endian::native == std::endian::little, "LAS is read by memcpy");

namespace tp::rgator {

namespace {

constexpr std::size_t kHeader10 = 227, kHeader13 = 235, kHeader14 = 375;
constexpr std::size_t kVlrHeader = 54;
// The smallest record of each point data format 0-10 (extra bytes may follow).
constexpr std::array<std::uint16_t, 11> kMinRecord{20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
constexpr std::size_t kChunkBytes = std::size_t(4) << 20;  // read at a time, whole records

template <class T>
T le(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

class LasInput {
 public:
  explicit LasInput(const std::filesystem::path& file) : name_(file.string()), in_(file) {
    if (!in_) throw InputError(name_ + ": cannot open the LAS file");
    std::error_code ec;
    size_ = std::filesystem::file_size(file, ec);
    if (ec) throw InputError(name_ + ": cannot read the LAS file's size: " + ec.message());
  }
  const std::string& name() const { return name_; }
  std::uint64_t size() const { return size_; }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(name_ + ": not a readable LAS file: " + why);
  }
  // `n` bytes at `offset`; the caller has checked that they are inside the file.
  void read(std::uint64_t offset, std::size_t n, std::vector<std::uint8_t>& out) {
    out.resize(n);
    in_.seekg(std::streamoff(offset));
    in_.read(reinterpret_cast<char*>(out.data()), std::streamsize(n));
    if (!in_) fail("reading " + std::to_string(n) + " bytes at byte " + std::to_string(offset));
  }

 private:
  std::string name_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
};

struct LasHeader {
  int minor = 0;
  std::uint16_t global_encoding = 0, header_size = 0, record_length = 0;
  std::uint32_t point_offset = 0, vlr_count = 0;
  std::uint8_t format = 0;
  std::uint64_t points = 0;
  Eigen::Vector3d scale, offset;
};

void checkVersionAndFormat(const LasInput& in, const LasHeader& h, int major) {
  if (major != 1 || h.minor > 4)
    in.fail("version " + std::to_string(major) + "." + std::to_string(h.minor) +
            " (LAS 1.0 to 1.4 are read)");
  const std::size_t need = h.minor >= 4 ? kHeader14 : h.minor == 3 ? kHeader13 : kHeader10;
  if (h.header_size < need)
    in.fail("a LAS 1." + std::to_string(h.minor) + " header has at least " + std::to_string(need) +
            " bytes, this one says " + std::to_string(h.header_size));
  if (h.header_size > in.size())
    in.fail("the header says it has " + std::to_string(h.header_size) + " bytes, the file " +
            std::to_string(in.size()));
  if (h.format & 0xC0)
    throw InputError(in.name() + ": a LAZ (LASzip-compressed) point format (" +
                     std::to_string(h.format) +
                     "): LASzip is not packaged for Debian 12; decompress it first (`laszip -i "
                     "in.laz -o out.las` or `pdal translate in.laz out.las`)");
  if (h.format > 10) in.fail("point data format " + std::to_string(h.format) + " (0 to 10 exist)");
  if (h.format >= 6 && h.minor < 4)
    in.fail("point data format " + std::to_string(h.format) + " in a LAS 1." +
            std::to_string(h.minor) + " file (formats 6 to 10 are LAS 1.4's)");
  if (h.record_length < kMinRecord[h.format])
    in.fail("point records of " + std::to_string(h.record_length) + " bytes (format " +
            std::to_string(h.format) + " has at least " + std::to_string(kMinRecord[h.format]) +
            ")");
}

void checkExtent(const LasInput& in, const LasHeader& h) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(h.scale[i]) || h.scale[i] == 0.0 || !std::isfinite(h.offset[i]))
      in.fail("the scale factors and offsets must be finite, the scales non-zero");
  if (h.point_offset < h.header_size || h.point_offset > in.size())
    in.fail("the point data starts at byte " + std::to_string(h.point_offset) +
            ", outside the file's " + std::to_string(h.header_size) + " to " +
            std::to_string(in.size()) + " bytes");
  if (h.points > (in.size() - h.point_offset) / h.record_length)
    in.fail("truncated: the header says " + std::to_string(h.points) + " points of " +
            std::to_string(h.record_length) + " bytes from byte " + std::to_string(h.point_offset) +
            ", the file has " + std::to_string(in.size()) + " bytes");
}

LasHeader readHeader(LasInput& in) {
  if (in.size() < kHeader10)
    in.fail(std::to_string(in.size()) + " bytes, fewer than a LAS header's " +
            std::to_string(kHeader10));
  std::vector<std::uint8_t> b;
  in.read(0, std::size_t(std::min<std::uint64_t>(in.size(), kHeader14)), b);
  if (std::memcmp(b.data(), "LASF", 4) != 0) in.fail("it does not start with \"LASF\"");
  LasHeader h;
  h.global_encoding = le<std::uint16_t>(&b[6]);
  h.minor = b[25];
  h.header_size = le<std::uint16_t>(&b[94]);
  h.point_offset = le<std::uint32_t>(&b[96]);
  h.vlr_count = le<std::uint32_t>(&b[100]);
  h.format = b[104];
  h.record_length = le<std::uint16_t>(&b[105]);
  h.points = le<std::uint32_t>(&b[107]);
  for (int i = 0; i < 3; ++i) {
    h.scale[i] = le<double>(&b[131 + 8 * i]);
    h.offset[i] = le<double>(&b[155 + 8 * i]);
  }
  checkVersionAndFormat(in, h, b[24]);
  if (h.minor >= 4) h.points = le<std::uint64_t>(&b[247]);  // the legacy count may be 0
  checkExtent(in, h);
  return h;
}

// What the VLRs say of the CRS: the GeoTIFF key directory and the WKT record.
struct LasCrs {
  std::vector<std::uint16_t> geokeys;
  std::string wkt;
};

LasCrs readCrsRecords(LasInput& in, const LasHeader& h) {
  LasCrs crs;
  std::uint64_t at = h.header_size;
  std::vector<std::uint8_t> b;
  for (std::uint32_t k = 0; k < h.vlr_count; ++k) {
    if (at + kVlrHeader > h.point_offset)
      in.fail("variable length record " + std::to_string(k) + " of " + std::to_string(h.vlr_count) +
              " runs into the point data at byte " + std::to_string(h.point_offset));
    in.read(at, kVlrHeader, b);
    const std::string user(reinterpret_cast<const char*>(&b[2]),
                           strnlen(reinterpret_cast<const char*>(&b[2]), 16));
    const std::uint16_t id = le<std::uint16_t>(&b[18]), length = le<std::uint16_t>(&b[20]);
    at += kVlrHeader;
    if (at + length > h.point_offset)
      in.fail("variable length record " + std::to_string(k) + " (" + std::to_string(length) +
              " bytes) runs into the point data at byte " + std::to_string(h.point_offset));
    const bool projection = user == "LASF_Projection" || user == "liblas";
    if (projection && (id == 34735 || id == 2112)) {
      in.read(at, length, b);
      if (id == 2112) crs.wkt.assign(b.begin(), std::find(b.begin(), b.end(), 0));
      for (std::size_t i = 0; id == 34735 && i + 1 < b.size(); i += 2)
        crs.geokeys.push_back(le<std::uint16_t>(&b[i]));
    }
    at += length;
  }
  return crs;
}

// A GeoTIFF key's value when it is stored in the directory itself (location 0).
std::optional<std::uint16_t> geoKey(const LasInput& in, const std::vector<std::uint16_t>& dir,
                                    std::uint16_t key) {
  if (dir.empty()) return std::nullopt;
  if (dir.size() < 4 || 4 + 4 * std::size_t(dir[3]) > dir.size())
    in.fail("the GeoTIFF key directory holds fewer keys than it says");
  for (std::size_t i = 4; i < 4 + 4 * std::size_t(dir[3]); i += 4)
    if (dir[i] == key && dir[i + 1] == 0) return dir[i + 3];
  return std::nullopt;
}

// Metres per unit of an EPSG linear unit code (GeoTIFF's ProjLinearUnits, VerticalUnits).
double unitMetres(const LasInput& in, std::uint16_t code, const char* key) {
  switch (code) {
    case 9001:
      return 1.0;
    case 9002:
      return 0.3048;
    case 9003:
      return 1200.0 / 3937.0;
    default:
      in.fail(std::string(key) + " is linear unit " + std::to_string(code) +
              ", not metre (9001), foot (9002) or US survey foot (9003)");
  }
}

constexpr std::uint16_t kModelType = 1024, kGeographicType = 2048, kProjectedType = 3072,
                        kLinearUnits = 3076, kVerticalUnits = 4099, kUserDefined = 32767;

struct Units {
  double xy = 1.0, z = 1.0;
  std::string how;
};

double crsMetres(const LasInput& in, const std::string& definition) {
  try {
    return crsLinearUnitMetres(definition);
  } catch (const InputError& e) {
    in.fail(std::string("its CRS: ") + e.what());
  }
}

Units unitsOf(const LasInput& in, const LasHeader& h, const LasCrs& crs) {
  Units u;
  const bool wkt_first = h.minor >= 4 && (h.global_encoding & 0x10) && !crs.wkt.empty();
  const auto linear = geoKey(in, crs.geokeys, kLinearUnits);
  const auto projected = geoKey(in, crs.geokeys, kProjectedType);
  if (!wkt_first && linear) {
    u.xy = unitMetres(in, *linear, "ProjLinearUnitsGeoKey");
    u.how = "GeoTIFF ProjLinearUnitsGeoKey " + std::to_string(*linear);
  } else if (!wkt_first && projected && *projected != kUserDefined) {
    u.xy = crsMetres(in, "EPSG:" + std::to_string(*projected));
    u.how = "EPSG:" + std::to_string(*projected);
  } else if (!crs.wkt.empty()) {
    u.xy = crsMetres(in, crs.wkt);
    u.how = "the WKT record";
  } else if (geoKey(in, crs.geokeys, kModelType) == 2 || geoKey(in, crs.geokeys, kGeographicType)) {
    in.fail(
        "its coordinates are longitude and latitude (a geographic CRS); a cloud needs a "
        "projected CRS");
  } else {
    u.how = "no CRS in the file: taken as metres";
  }
  u.z = u.xy;
  if (const auto vertical = geoKey(in, crs.geokeys, kVerticalUnits)) {
    u.z = unitMetres(in, *vertical, "VerticalUnitsGeoKey");
    u.how += ", z by VerticalUnitsGeoKey " + std::to_string(*vertical);
  }
  return u;
}

}  // namespace

CloudFile readLasFile(const std::filesystem::path& file, const Eigen::Isometry3d& to_frame) {
  LasInput in(file);
  const LasHeader h = readHeader(in);
  const Units units = unitsOf(in, h, readCrsRecords(in, h));
  const Eigen::Vector3d metres(units.xy, units.xy, units.z);
  const Eigen::Vector3d scale = h.scale.cwiseProduct(metres),
                        offset = h.offset.cwiseProduct(metres);
  CloudFile out;
  out.units = units.how;
  out.points_read = h.points;
  out.cloud.reserve(h.points);
  std::vector<std::uint8_t> chunk;
  const std::size_t per_read = std::max<std::size_t>(1, kChunkBytes / h.record_length);
  for (std::uint64_t first = 0; first < h.points; first += per_read) {
    const std::size_t n = std::size_t(std::min<std::uint64_t>(per_read, h.points - first));
    in.read(h.point_offset + first * h.record_length, n * h.record_length, chunk);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint8_t* r = chunk.data() + i * h.record_length;
      const Eigen::Vector3d raw(le<std::int32_t>(r), le<std::int32_t>(r + 4),
                                le<std::int32_t>(r + 8));
      const Eigen::Vector3f p = (to_frame * (raw.cwiseProduct(scale) + offset)).cast<float>();
      out.cloud.push_back({p.x(), p.y(), p.z()});
    }
  }
  out.non_finite = dropNonFinite(out.cloud);
  return out;
}

}  // namespace tp::rgator
