#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tp::perception {

// The header of a PCD v0.7 file, checked against the format's specification (PCL's
// "The PCD (Point Cloud Data) file format"): the entries VERSION FIELDS SIZE TYPE [COUNT] WIDTH
// HEIGHT [VIEWPOINT] POINTS DATA, each once and in this order, lines starting with '#' being
// comments. pcl::PCDReader of PCL 1.13 trusts a header's layout (a FIELDS line after SIZE, a
// binary_compressed block that claims fewer bytes than the points need, ...) and then writes
// past its buffers; PCL is not built with sanitizers, so the damage shows up later and
// elsewhere (found by the PCD fuzzer, tests/fuzz). readPcdHeader() is therefore the one gate
// in front of PCL: what passes it is a header PCL parses as written.
struct PcdHeader {
  struct Field {
    std::string name;
    unsigned size = 0;  // bytes of one element: 1, 2, 4 or 8
    char type = 'F';    // 'I' signed, 'U' unsigned, 'F' floating point
    std::uint32_t count = 1;
    std::uint64_t offset = 0;  // bytes from the start of a point
  };
  enum class Encoding { kAscii, kBinary, kBinaryCompressed };

  std::vector<Field> fields;
  std::uint64_t width = 0, height = 0, points = 0;
  std::uint64_t point_step = 0;                 // bytes of one point
  double viewpoint[7] = {0, 0, 0, 1, 0, 0, 0};  // tx ty tz qw qx qy qz
  Encoding encoding = Encoding::kAscii;
  std::uint64_t data_offset = 0;  // the first byte after the DATA line
};

// The largest cloud accepted, in bytes of point data (points x point_step): a header can claim
// any size, and the reader allocates it before it reads a byte.
inline constexpr std::uint64_t kMaxPcdDataBytes = std::uint64_t(1) << 30;

// Reads and checks the header of `file`, and that the data after it can hold what the header
// claims (binary: the bytes; binary_compressed: the block sizes; ascii: enough characters).
// Throws InputError "<file>:<line>: ..." on the first problem.
PcdHeader readPcdHeader(const std::string& file);

}  // namespace tp::perception
