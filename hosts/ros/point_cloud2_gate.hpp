#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace tp::ros1 {

// Vets a serialized sensor_msgs/PointCloud2 (the ROS 1 wire format, little-endian) before roscpp
// deserializes it: roscpp resizes a vector to the count its 4-byte prefix claims before it reads
// an element, so a corrupt `fields` or `data` count made it allocate gigabytes (the rosbag
// fuzzer's finding). Checked: every length prefix (frame_id, fields and each field's name,
// data) within the bytes that are left, a field taking at least its 13 serialized bytes.
// Throws InputError "<where>: ..." naming the part and the byte offset.
void checkSerializedPointCloud2(const std::uint8_t* bytes, std::size_t size,
                                const std::string& where);

}  // namespace tp::ros1
