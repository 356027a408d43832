// LAS clouds: the real airborne files of ../shared/data/lidar against the PCD made of the same
// points elsewhere and against their own headers' extents; LAS 1.4 and every malformed header
// on small files written here.
#include "las_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <vector>

#include "cloud_file.hpp"
#include "replay_fixtures.hpp"
#include "test_support.hpp"
#include "tp/diagnostics.hpp"
#include "tp/io/crs.hpp"

namespace tp::rgator {
namespace {

namespace fs = std::filesystem;

using test::lidarData;

std::string errorOf(const fs::path& file) {
  try {
    readCloudFile(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

#define EXPECT_REFUSED(file, text)                                    \
  do {                                                                \
    const std::string what = errorOf(file);                           \
    EXPECT_NE(what.find((file).string()), std::string::npos) << what; \
    EXPECT_NE(what.find(text), std::string::npos) << what;            \
  } while (0)

Eigen::Isometry3d shifted(double dx, double dy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(dx, dy, 0.0);
  return t;
}

TEST(LasFile, TheTopographyTileIsThePointsOfItsPcdTwin) {
  const fs::path las = lidarData("Topography.las"), pcd = lidarData("Topography_local.pcd");
  REQUIRE_SHARED_DATA(las);
  REQUIRE_SHARED_DATA(pcd);
  // PROVENANCE.md: the PCD holds the same points, x, y shifted by (-273357, -5274357) m.
  const CloudFile a = readCloudFile(las, shifted(-273357.0, -5274357.0));
  const CloudFile b = readCloudFile(pcd);
  EXPECT_EQ(a.units, "EPSG:2949");  // Quebec MTM 7, metres
  EXPECT_EQ(a.points_read, 73403u);
  ASSERT_EQ(a.cloud.size(), b.cloud.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.cloud.size(); ++i)
    worst = std::max({worst, double(std::abs(a.cloud[i].x - b.cloud[i].x)),
                      double(std::abs(a.cloud[i].y - b.cloud[i].y)),
                      double(std::abs(a.cloud[i].z - b.cloud[i].z))});
  EXPECT_LT(worst, 1e-3) << "the LAS and PCD points differ by up to " << worst << " m";
}

// The public header's extent, read here by offset (LAS 1.2: max x, min x, max y, ... at 179).
std::array<double, 6> headerExtent(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<char> b(227);
  in.read(b.data(), 227);
  std::array<double, 6> e;
  std::memcpy(e.data(), b.data() + 179, sizeof e);
  return e;
}

TEST(LasFile, AutzenInFeetBecomesMetresWithinItsHeadersExtent) {
  const fs::path las = lidarData("autzen_trim.las");
  REQUIRE_SHARED_DATA(las);
  // Far from 0 in float: the header's minimum corner as origin keeps centimetres.
  const std::array<double, 6> e = headerExtent(las);  // feet
  const double ft = 0.3048;
  const CloudFile c = readCloudFile(las, shifted(-e[1] * ft, -e[3] * ft));
  EXPECT_EQ(c.units, "GeoTIFF ProjLinearUnitsGeoKey 9002");  // international foot
  ASSERT_EQ(c.cloud.size(), 110000u);                        // PROVENANCE.md
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const auto& p : c.cloud) {
    lo = lo.cwiseMin(p.getVector3fMap().cast<double>());
    hi = hi.cwiseMax(p.getVector3fMap().cast<double>());
  }
  const double tol = 0.01 * ft + 1e-4;  // the file's 0.01 ft steps, float rounding
  EXPECT_NEAR(lo.x(), 0.0, tol);
  EXPECT_NEAR(lo.y(), 0.0, tol);
  EXPECT_NEAR(hi.x(), (e[0] - e[1]) * ft, tol);
  EXPECT_NEAR(hi.y(), (e[2] - e[3]) * ft, tol);
  EXPECT_NEAR(lo.z(), e[5] * ft, tol);
  EXPECT_NEAR(hi.z(), e[4] * ft, tol);
}

TEST(LasFile, LazIsRefusedWithHowToDecompressIt) {
  const fs::path laz = lidarData("Topography.laz");
  REQUIRE_SHARED_DATA(laz);
  EXPECT_REFUSED(laz, "LAZ (LASzip-compressed)");
  EXPECT_REFUSED(laz, "laszip -i in.laz -o out.las");
}

// A small LAS file as the specification lays it out, to vary what the real files fix.
struct LasSpec {
  int minor = 4;
  std::uint8_t format = 6;
  std::uint16_t record_length = 30;
  std::string wkt;  // a WKT record when not empty (and the WKT bit of 1.4)
  std::vector<std::uint16_t> geokeys;
  std::vector<std::array<std::int32_t, 3>> points{{100, -200, 300}, {0, 0, 0}, {7, 8, 9}};
  double scale = 0.001;
  Eigen::Vector3d offset{500000.0, 4000000.0, 10.0};
  std::int64_t count_delta = 0;  // how far the header's count is off
};

template <class T>
void put(std::vector<std::uint8_t>& b, std::size_t at, T v) {
  if (b.size() < at + sizeof v) b.resize(at + sizeof v);
  std::memcpy(b.data() + at, &v, sizeof v);
}

void putVlr(std::vector<std::uint8_t>& b, const char* user, std::uint16_t id,
            const std::vector<std::uint8_t>& body) {
  const std::size_t at = b.size();
  b.resize(at + 54);
  std::memcpy(b.data() + at + 2, user, std::strlen(user));
  put(b, at + 18, id);
  put(b, at + 20, std::uint16_t(body.size()));
  b.insert(b.end(), body.begin(), body.end());
}

std::vector<std::uint8_t> lasBytes(const LasSpec& s) {
  const std::uint16_t header = s.minor >= 4 ? 375 : s.minor == 3 ? 235 : 227;
  std::vector<std::uint8_t> b(header, 0);
  std::memcpy(b.data(), "LASF", 4);
  put(b, 6, std::uint16_t(s.minor >= 4 && !s.wkt.empty() ? 0x10 : 0));
  b[24] = 1, b[25] = std::uint8_t(s.minor);
  put(b, 94, header);
  put(b, 100, std::uint32_t((s.wkt.empty() ? 0 : 1) + (s.geokeys.empty() ? 0 : 1)));
  b[104] = s.format;
  put(b, 105, s.record_length);
  const std::uint64_t count = std::uint64_t(std::int64_t(s.points.size()) + s.count_delta);
  if (s.minor >= 4)
    put(b, 247, count);
  else
    put(b, 107, std::uint32_t(count));
  for (int i = 0; i < 3; ++i) put(b, 131 + 8 * i, s.scale), put(b, 155 + 8 * i, s.offset[i]);
  if (!s.wkt.empty())
    putVlr(b, "LASF_Projection", 2112, std::vector<std::uint8_t>(s.wkt.begin(), s.wkt.end()));
  if (!s.geokeys.empty()) {
    std::vector<std::uint8_t> body(2 * s.geokeys.size());
    std::memcpy(body.data(), s.geokeys.data(), body.size());
    putVlr(b, "LASF_Projection", 34735, body);
  }
  put(b, 96, std::uint32_t(b.size()));
  for (const auto& p : s.points) {
    const std::size_t at = b.size();
    b.resize(at + s.record_length);
    std::memcpy(b.data() + at, p.data(), 12);
  }
  return b;
}

fs::path writeLas(const tp::test::TempDir& dir, const std::string& name, const LasSpec& s) {
  const std::vector<std::uint8_t> b = lasBytes(s);
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), b.size());
  return p;
}

TEST(LasFile, Las14WithAWktRecordIsReadInItsUnits) {
  tp::test::TempDir dir;
  LasSpec s;
  s.wkt = crsWktFromUserInput("EPSG:32611");  // UTM 11N, metres
  const fs::path p = writeLas(dir, "utm.las", s);
  const CloudFile c = readCloudFile(p, shifted(-500000.0, -4000000.0));
  EXPECT_EQ(c.units, "the WKT record");
  ASSERT_EQ(c.cloud.size(), 3u);
  EXPECT_NEAR(c.cloud[0].x, 0.1f, 1e-6);
  EXPECT_NEAR(c.cloud[0].y, -0.2f, 1e-6);
  EXPECT_NEAR(c.cloud[0].z, 10.3f, 1e-5);
  EXPECT_NEAR(c.cloud[2].z, 10.009f, 1e-5);

  // US survey feet by the GeoTIFF keys of an older file, z in metres by VerticalUnitsGeoKey.
  LasSpec f;
  f.minor = 2, f.format = 1, f.record_length = 28, f.offset = {0, 0, 0}, f.scale = 1.0;
  f.geokeys = {1, 1, 0, 2, 3076, 0, 1, 9003, 4099, 0, 1, 9001};
  const CloudFile g = readCloudFile(writeLas(dir, "feet.las", f));
  EXPECT_NEAR(g.cloud[0].x, 100.0 * 1200.0 / 3937.0, 1e-4);
  EXPECT_EQ(g.cloud[0].z, 300.0f);
  EXPECT_NE(g.units.find("VerticalUnitsGeoKey 9001"), std::string::npos) << g.units;

  LasSpec none = f;
  none.geokeys.clear();
  const CloudFile n = readCloudFile(writeLas(dir, "local.las", none));
  EXPECT_EQ(n.units, "no CRS in the file: taken as metres");
  EXPECT_EQ(n.cloud[0].x, 100.0f);
}

TEST(LasFile, MalformedFilesNameTheFileAndWhatIsWrong) {
  tp::test::TempDir dir;
  const auto variant = [&](const std::string& name, auto change) {
    LasSpec s;
    change(s);
    return writeLas(dir, name, s);
  };
  EXPECT_REFUSED(dir.write("short.las", "LASF"), "fewer than a LAS header's 227");
  EXPECT_REFUSED(dir.write("text.las", std::string(400, 'x')), "does not start with \"LASF\"");
  EXPECT_REFUSED(variant("v15.las", [](LasSpec& s) { s.minor = 5; }), "version 1.5");
  EXPECT_REFUSED(variant("f11.las", [](LasSpec& s) { s.format = 11; }), "point data format 11");
  EXPECT_REFUSED(variant("f6in12.las",
                         [](LasSpec& s) {
                           s.minor = 2;
                           s.record_length = 30;
                         }),
                 "formats 6 to 10 are LAS 1.4's");
  EXPECT_REFUSED(variant("short_records.las", [](LasSpec& s) { s.record_length = 29; }),
                 "point records of 29 bytes (format 6 has at least 30)");
  EXPECT_REFUSED(variant("truncated.las", [](LasSpec& s) { s.count_delta = 1; }),
                 "truncated: the header says 4 points of 30 bytes");
  EXPECT_REFUSED(variant("huge.las", [](LasSpec& s) { s.count_delta = std::int64_t(1) << 62; }),
                 "truncated");
  EXPECT_REFUSED(variant("zero_scale.las", [](LasSpec& s) { s.scale = 0.0; }),
                 "the scales non-zero");
  EXPECT_REFUSED(
      variant("degrees.las", [](LasSpec& s) { s.geokeys = {1, 1, 0, 1, 2048, 0, 1, 4326}; }),
      "longitude and latitude");
  EXPECT_REFUSED(
      variant("miles.las", [](LasSpec& s) { s.geokeys = {1, 1, 0, 1, 3076, 0, 1, 9093}; }),
      "linear unit 9093");
  EXPECT_REFUSED(variant("short_keys.las", [](LasSpec& s) { s.geokeys = {1, 1, 0, 5, 3076, 0}; }),
                 "fewer keys than it says");
  EXPECT_REFUSED(variant("bad_wkt.las", [](LasSpec& s) { s.wkt = "PROJCS[nonsense"; }),
                 "its CRS: unknown coordinate reference system");
  // A VLR that claims more bytes than lie before the points.
  LasSpec s;
  s.wkt = crsWktFromUserInput("EPSG:32611");
  std::vector<std::uint8_t> b = lasBytes(s);
  put(b, 375 + 20, std::uint16_t(60000));
  const fs::path vlr = dir / "vlr.las";
  std::ofstream(vlr, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), b.size());
  EXPECT_REFUSED(vlr, "variable length record 0 (60000 bytes) runs into the point data");
}

// Inputs the LAS fuzzer (tests/fuzz/las_fuzzer.cpp) found, kept as regressions.
TEST(LasFileFuzzRegression, AHeaderLongerThanTheFileIsRefused) {
  // A LAS 1.4 header of 46774 bytes in a file of 247: its 1.4 fields were read past the end.
  const fs::path file =
      fs::path(tp::test::sourceDir()) / "tests/fuzz/regressions/las14_header_past_the_file.las";
  EXPECT_REFUSED(file, "the header says it has 46774 bytes, the file 247");
}

}  // namespace
}  // namespace tp::rgator
