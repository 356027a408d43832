#include "point_cloud2_gate.hpp"

#include "tp/diagnostics.hpp"

namespace tp::ros1 {

namespace {

// Serialized sizes (wiki.ros.org/msg): a PointField is name (4 + n), offset (4), datatype (1)
// and count (4).
constexpr std::size_t kPointFieldMinBytes = 13;

class WireReader {
 public:
  WireReader(const std::uint8_t* bytes, std::size_t size, const std::string& where)
      : bytes_(bytes), size_(size), where_(where) {}

  std::uint32_t u32(const char* what) {
    need(4, what);
    const std::uint8_t* p = bytes_ + at_;
    at_ += 4;
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
           std::uint32_t(p[3]) << 24;
  }
  void skip(std::size_t n, const char* what) {
    need(n, what);
    at_ += n;
  }
  // A length prefix, then that many bytes (a string or a uint8[]).
  void bytes(const char* what) { skip(u32(what), what); }
  // A count prefix of elements that take at least `min_bytes` each.
  std::uint32_t count(const char* what, std::size_t min_bytes) {
    const std::size_t at = at_;
    const std::uint32_t n = u32(what);
    if (n > left() / min_bytes)
      fail(std::string(what) + " claims " + std::to_string(n) + " entries at byte " +
           std::to_string(at) + ", but only " + std::to_string(left()) + " bytes are left");
    return n;
  }

 private:
  std::size_t left() const { return size_ - at_; }
  void need(std::size_t n, const char* what) {
    if (n > left())
      fail(std::string(what) + " needs " + std::to_string(n) + " bytes at byte " +
           std::to_string(at_) + ", but only " + std::to_string(left()) + " are left");
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(where_ + ": a corrupt sensor_msgs/PointCloud2 (" + std::to_string(size_) +
                     " bytes): " + why);
  }

  const std::uint8_t* bytes_;
  std::size_t size_, at_ = 0;
  const std::string& where_;
};

}  // namespace

void checkSerializedPointCloud2(const std::uint8_t* bytes, std::size_t size,
                                const std::string& where) {
  WireReader r(bytes, size, where);
  r.skip(12, "header.seq and header.stamp");
  r.bytes("header.frame_id");
  r.skip(8, "height and width");
  for (std::uint32_t n = r.count("fields", kPointFieldMinBytes); n > 0; --n) {
    r.bytes("a field's name");
    r.skip(9, "a field's offset, datatype and count");
  }
  r.skip(9, "is_bigendian, point_step and row_step");
  r.bytes("data");
  r.skip(1, "is_dense");
}

}  // namespace tp::ros1
