// A LAS file through readCloudFile (las_file.cpp: header, VLRs with the CRS, point records),
// moved by a shift as a world-frame manifest cloud is.
#include <cstdint>

#include "cloud_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = tp::fuzz::scratchDir() / "cloud.las";
  tp::fuzz::writeBytes(file, tp::fuzz::asText(data, size));
  Eigen::Isometry3d to_frame = Eigen::Isometry3d::Identity();
  to_frame.translation() = Eigen::Vector3d(-273357.0, -5274357.0, 0.0);
  tp::fuzz::expectOnlyInputError([&] { (void)tp::rgator::readCloudFile(file, to_frame); });
  return 0;
}
