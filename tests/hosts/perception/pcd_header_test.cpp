// readPcdHeader(): the real clouds of ../shared/data and PCL's own writer pass it with the layout
// PCL reads; each way a header can lie to pcl::PCDReader is refused with the file and line.
#include "pcd_header.hpp"

#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "sensor_log.hpp"
#include "test_support.hpp"
#include "tp/diagnostics.hpp"

namespace tp::perception {
namespace {

namespace fs = std::filesystem;

const std::string kAsciiHeader =
    "# .PCD v0.7 - Point Cloud Data file format\n"
    "VERSION 0.7\n"
    "FIELDS x y z label\n"
    "SIZE 4 4 4 4\n"
    "TYPE F F F U\n"
    "COUNT 1 1 1 1\n"
    "WIDTH 2\n"
    "HEIGHT 1\n"
    "VIEWPOINT 0 0 0 1 0 0 0\n"
    "POINTS 2\n"
    "DATA ascii\n";
const std::string kAsciiData = "1 2 3 4\n5 6 7 8\n";

// The message readPcdHeader() throws for `text`, or "" when it accepts it.
std::string refusal(const std::string& text) {
  test::TempDir dir;
  try {
    (void)readPcdHeader(dir.write("c.pcd", text).string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

pcl::PointCloud<pcl::PointXYZ> threePoints() {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int i = 0; i < 3; ++i) c.push_back(pcl::PointXYZ(0.5f * i, 1.0f, -2.0f));
  return c;
}

TEST(PcdHeader, TheSharedDataCloudsPassWithTheirLayout) {
  const fs::path data = test::sharedDataDir();
  if (data.empty()) GTEST_SKIP() << "../shared/data is not here";
  const PcdHeader ascii = readPcdHeader((data / "lidar/Topography_local.pcd").string());
  ASSERT_EQ(ascii.fields.size(), 4u);
  EXPECT_EQ(ascii.fields[3].name, "label");
  EXPECT_EQ(ascii.fields[3].type, 'U');
  EXPECT_EQ(ascii.fields[3].offset, 12u);
  EXPECT_EQ(ascii.points, 73403u);
  EXPECT_EQ(ascii.encoding, PcdHeader::Encoding::kAscii);

  const std::string autzen = (data / "lidar/autzen-utm.pcd").string();
  const PcdHeader binary = readPcdHeader(autzen);
  EXPECT_EQ(binary.fields.size(), 16u);
  EXPECT_EQ(binary.encoding, PcdHeader::Encoding::kBinary);
  // PCL, given the same file, lays it out the same way.
  pcl::PCLPointCloud2 blob;
  ASSERT_EQ(pcl::io::loadPCDFile(autzen, blob), 0);
  EXPECT_EQ(blob.point_step, binary.point_step);
  for (std::size_t i = 0; i < blob.fields.size(); ++i)
    EXPECT_EQ(blob.fields[i].offset, binary.fields[i].offset) << blob.fields[i].name;
}

TEST(PcdHeader, EveryEncodingPclWritesPassesAndReadsBack) {
  test::TempDir dir;
  pcl::PCDWriter writer;
  const auto cloud = threePoints();
  for (const int encoding : {0, 1, 2}) {
    const std::string file = (dir / ("e" + std::to_string(encoding) + ".pcd")).string();
    const int written = encoding == 0   ? writer.writeASCII(file, cloud)
                        : encoding == 1 ? writer.writeBinary(file, cloud)
                                        : writer.writeBinaryCompressed(file, cloud);
    ASSERT_EQ(written, 0);
    const PcdHeader h = readPcdHeader(file);
    EXPECT_EQ(int(h.encoding), encoding);
    EXPECT_EQ(h.points, 3u);
    const pcl::PCLPointCloud2 blob = readPcdBlob(file);
    EXPECT_EQ(blob.width * blob.height, 3u);
    EXPECT_EQ(blob.data.size(), 3 * h.point_step);
  }
}

TEST(PcdHeader, AValidHeaderPassesAndComputesOffsetsFromSizeAndCount) {
  const std::string counted = replaced(replaced(kAsciiHeader, "COUNT 1 1 1 1", "COUNT 1 1 1 3"),
                                       "SIZE 4 4 4 4", "SIZE 4 4 4 2");
  EXPECT_EQ(refusal(kAsciiHeader + kAsciiData), "");
  test::TempDir dir;
  const PcdHeader h =
      readPcdHeader(dir.write("c.pcd", counted + "1 2 3 4 4 4\n5 6 7 8 8 8\n").string());
  EXPECT_EQ(h.point_step, 18u);
  EXPECT_EQ(h.fields[3].count, 3u);
  EXPECT_EQ(h.fields[3].offset, 12u);
  // COUNT is optional (1 each), and so is VIEWPOINT.
  EXPECT_EQ(refusal(replaced(replaced(kAsciiHeader, "COUNT 1 1 1 1\n", ""),
                             "VIEWPOINT 0 0 0 1 0 0 0\n", "") +
                    kAsciiData),
            "");
}

// Each lie names the line it is on.
TEST(PcdHeader, EntriesOutOfOrderRepeatedOrUnknownAreRefused) {
  const std::string refields =
      replaced(kAsciiHeader, "TYPE F F F U\n", "FIELDS a b c d e\nTYPE F F F U\n");
  EXPECT_NE(refusal(refields + kAsciiData).find("c.pcd:5: corrupt PCD header: 'FIELDS' repeated"),
            std::string::npos)
      << refusal(refields + kAsciiData);
  EXPECT_NE(refusal(replaced(kAsciiHeader, "HEIGHT 1\n", "") + kAsciiData)
                .find("'HEIGHT' is missing before 'VIEWPOINT'"),
            std::string::npos);
  EXPECT_NE(refusal(replaced(kAsciiHeader, "FIELDS", "FIELDSX") + kAsciiData)
                .find("c.pcd:3: corrupt PCD header: unknown entry 'FIELDSX'"),
            std::string::npos);
  EXPECT_NE(refusal(replaced(kAsciiHeader, "VERSION 0.7", "VERSION 0.6") + kAsciiData)
                .find("VERSION must be 0.7"),
            std::string::npos);
  EXPECT_NE(refusal(replaced(kAsciiHeader, "DATA ascii\n", "")).find("no DATA line"),
            std::string::npos);
  EXPECT_NE(refusal(replaced(kAsciiHeader, "WIDTH 2", " WIDTH 2") + kAsciiData)
                .find("starts with a blank"),
            std::string::npos);
}

TEST(PcdHeader, ValuesOutsideTheFormatAreRefused) {
  const auto refuses = [](const std::string& from, const std::string& to, const std::string& why) {
    const std::string what = refusal(replaced(kAsciiHeader, from, to) + kAsciiData);
    EXPECT_NE(what.find(why), std::string::npos) << to << ": " << what;
  };
  refuses("SIZE 4 4 4 4", "SIZE 4 4 4", "SIZE has 3 values for 4 FIELDS");
  refuses("SIZE 4 4 4 4", "SIZE 4 4 4 3", "SIZE of 'label' is 3 (1, 2, 4 or 8 bytes)");
  refuses("SIZE 4 4 4 4", "SIZE 4 4 4 -4", "is not an integer");
  refuses("TYPE F F F U", "TYPE F F F X", "TYPE of 'label' is 'X' (I, U or F)");
  refuses("SIZE 4 4 4 4", "SIZE 4 4 2 4", "'z' is a float of 2 bytes (4 or 8)");
  refuses("COUNT 1 1 1 1", "COUNT 1 1 1 0", "COUNT of 'label' is 0");
  refuses("COUNT 1 1 1 1", "COUNT 1 1 1 4000000000", "is not an integer in [0, 1073741824]");
  refuses("POINTS 2", "POINTS 3", "POINTS 3 is not WIDTH x HEIGHT = 2 x 1");
  refuses("WIDTH 2", "WIDTH 2 2", "WIDTH takes one value");
  refuses("VIEWPOINT 0 0 0 1 0 0 0", "VIEWPOINT 0 0 0 1 0 nan 0", "not a finite number");
  refuses("DATA ascii", "DATA binary_lzma", "DATA is 'binary_lzma'");
  refuses("WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2",
          "WIDTH 100000000\nHEIGHT 100\nPOINTS 10000000000",
          "are more than 1073741824 bytes (the limit)");
}

// PCL reads on after DATA while lines begin with an entry's name; binary data that does is
// refused, anything else after DATA is data.
TEST(PcdHeader, DataThatPclWouldReadAsHeaderLinesIsRefused) {
  const std::string binary = replaced(kAsciiHeader, "DATA ascii", "DATA binary");
  const std::string points(32, 'x');
  for (const std::string lead : {"FIELDS a", "COLUMNS", "\n\n# c\n  SIZEZ", "DATA binary\n"}) {
    const std::string what = refusal(binary + lead + points);
    EXPECT_NE(what.find("which PCL would read as a header line"), std::string::npos)
        << lead << ": " << what;
  }
  for (const std::string& lead :
       std::vector<std::string>{"xFIELDS", "# c\nxx", " \nFIELDS", std::string("\0FIELDS", 7)})
    EXPECT_EQ(refusal(binary + lead + points), "") << lead;
}

TEST(PcdHeader, CrlfLinesPassButACarriageReturnLineIsRefused) {
  std::string crlf;
  for (const char c : kAsciiHeader) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(refusal(crlf + kAsciiData), "");
  test::TempDir dir;  // and PCL reads it as its header says
  const pcl::PCLPointCloud2 blob = readPcdBlob(dir.write("c.pcd", crlf + kAsciiData).string());
  EXPECT_EQ(blob.fields.size(), 4u);
  EXPECT_EQ(blob.width * blob.height, 2u);
  EXPECT_NE(refusal(replaced(kAsciiHeader, "WIDTH 2\n", "WIDTH 2\n\r\n") + kAsciiData)
                .find("c.pcd:8: corrupt PCD header: a line of a carriage return only"),
            std::string::npos);
}

TEST(PcdHeader, DataShorterThanTheHeaderClaimsIsRefused) {
  EXPECT_NE(refusal(kAsciiHeader + "1 2 3 4\n").find("8 characters for 2 points"),
            std::string::npos);
  const std::string binary = replaced(kAsciiHeader, "DATA ascii", "DATA binary");
  EXPECT_NE(refusal(binary + std::string(31, 'x')).find("31 data bytes for 2 points of 16 bytes"),
            std::string::npos);
  EXPECT_EQ(refusal(binary + std::string(32, 'x')), "");
}

// The block sizes binary_compressed stores after DATA: PCL 1.13 sizes its buffer from the
// second and then writes the points the header claims into it.
TEST(PcdHeader, ACompressedBlockThatDoesNotHoldThePointsIsRefused) {
  const std::string head = replaced(kAsciiHeader, "DATA ascii", "DATA binary_compressed");
  const auto block = [&](std::uint32_t packed, std::uint32_t unpacked, std::size_t bytes) {
    std::string s = head;
    s.append(reinterpret_cast<const char*>(&packed), 4);
    s.append(reinterpret_cast<const char*>(&unpacked), 4);
    return refusal(s + std::string(bytes, 'z'));
  };
  EXPECT_NE(block(10, 16, 10).find("unpacks to 16 bytes, not the 32 of 2 points"),
            std::string::npos);
  EXPECT_NE(block(10, 32, 9).find("block of 10 bytes has 9 in the file"), std::string::npos);
  EXPECT_NE(block(0, 32, 0).find("block of 0 bytes cannot unpack to 32"), std::string::npos);
  EXPECT_NE(refusal(head + "abc").find("no compressed block sizes"), std::string::npos);
  EXPECT_EQ(block(10, 32, 10), "");  // plausible sizes pass; PCL then checks the LZF stream
}

TEST(PcdHeader, ACorruptCompressedStreamWithPlausibleSizesIsAnInputError) {
  const std::string head = replaced(kAsciiHeader, "DATA ascii", "DATA binary_compressed");
  std::string s = head;
  const std::uint32_t sizes[2] = {10, 32};
  s.append(reinterpret_cast<const char*>(sizes), 8);
  test::TempDir dir;
  EXPECT_THROW((void)readPcdBlob(dir.write("c.pcd", s + std::string(10, '\xff')).string()),
               InputError);
}

}  // namespace
}  // namespace tp::perception
