// Inputs the PCD fuzzer (tests/fuzz/pcd_fuzzer.cpp) found, kept as regressions: a corrupt
// cloud in a sensor log must be refused with InputError, never read out of bounds.
#include <gtest/gtest.h>

#include <fstream>

#include "sensor_log.hpp"
#include "test_support.hpp"
#include "tp/diagnostics.hpp"

namespace tp::perception {
namespace {

namespace fs = std::filesystem;

// A valid one-scan log whose cloud is then replaced by `regression`.
fs::path logWithCloud(const test::TempDir& dir, const std::string& regression) {
  const fs::path log = dir / "log";
  {
    SensorLogWriter w(log);
    LidarScan scan;
    for (int i = 0; i < 5; ++i) scan.cloud.push_back(pcl::PointXYZ(0.1f * i, 1.0f, -0.5f));
    w.addScan(scan);
    w.finish();
  }
  fs::copy_file(test::sourceDir() + "/tests/fuzz/regressions/" + regression,
                log / "clouds" / "000000.pcd", fs::copy_options::overwrite_existing);
  return log;
}

// A header that is parsed into fields whose offsets or count exceed what the data holds:
// pcl::fromPCLPointCloud2 (PCL 1.13) copied past the end of the blob (heap-buffer-overflow
// under ASan). readPcdBlob now checks every field against point_step and the data size against
// width x height x point_step, for every reader of PCD files.
TEST(SensorLogFuzzRegression, ACloudShorterThanItsHeaderIsAnInputError) {
  test::TempDir dir;
  const SensorLogReader reader(logWithCloud(dir, "pcd_short_data.pcd"));
  EXPECT_THROW(reader.scan(0), InputError);
}

// A binary_compressed cloud whose block says it unpacks to 4 bytes where its 5 points need 60:
// pcl::PCDReader (PCL 1.13) sized its buffer from the block and then copied all 5 points
// (heap-buffer-overflow inside PCL, which CI's fuzzer saw only as a corrupted heap later, in
// another input). readPcdHeader() now refuses it before PCL reads the file.
TEST(SensorLogFuzzRegression, ACompressedBlockSmallerThanItsPointsIsAnInputError) {
  test::TempDir dir;
  const SensorLogReader reader(logWithCloud(dir, "pcd_compressed_block_too_small.pcd"));
  try {
    (void)reader.scan(0);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unpacks to 4 bytes, not the 60"), std::string::npos)
        << e.what();
  }
}

// A binary cloud whose data begins with "COLUMNS": pcl::PCDReader::readHeader (PCL 1.13) reads
// on after DATA, takes the line for a FIELDS line and then reads freed memory
// (heap-use-after-free in pcl::PCDReader::read).
TEST(SensorLogFuzzRegression, DataThatBeginsLikeAHeaderLineIsAnInputError) {
  test::TempDir dir;
  const SensorLogReader reader(logWithCloud(dir, "pcd_data_begins_with_columns.pcd"));
  EXPECT_THROW(reader.scan(0), InputError);
}

}  // namespace
}  // namespace tp::perception
