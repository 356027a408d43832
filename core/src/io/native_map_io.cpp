#include "tp/io/native_map_io.hpp"

#include <algorithm>
#include <bit>
#include <boost/crc.hpp>
#include <cstring>
#include <fstream>
#include <set>
#include <type_traits>

#include "tp/diagnostics.hpp"
#include "tp/io/atomic_file.hpp"

namespace tp {
namespace fs = std::filesystem;

namespace {

// 0x89 catches 7-bit transfers, \r\n catches newline translation (the PNG trick).
constexpr char kMagic[8] = {'\x89', 'T', 'P', 'M', 'A', 'P', '\r', '\n'};
constexpr std::size_t kHeaderBytes = 56;
constexpr std::size_t kCrcBytes = 4;

std::uint32_t crc32(const char* data, std::size_t n) {
  boost::crc_32_type crc;  // the zlib/PNG polynomial, so `crc32` tools can check a file
  crc.process_bytes(data, n);
  return crc.checksum();
}

// Appends fixed-width little-endian values whatever the host's byte order.
class Writer {
 public:
  template <class T>
  void put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
    out_.append(b, sizeof(T));
  }
  void putString(const std::string& s) {
    put(std::uint32_t(s.size()));
    out_ += s;
  }
  template <class T>
  void putArray(const std::vector<T>& values) {
    if constexpr (std::endian::native == std::endian::little) {
      out_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    } else {
      for (T v : values) put(v);
    }
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

// Reads what Writer wrote; every read first checks that the bytes are there, so a corrupt
// count can neither run past the end nor make us allocate more than the file holds.
class Reader {
 public:
  Reader(const std::string& bytes, std::size_t end, const fs::path& file)
      : bytes_(bytes), end_(end), file_(file) {}

  std::size_t offset() const { return pos_; }
  std::size_t remaining() const { return end_ - pos_; }

  void need(std::size_t n, const char* what) const {
    if (n > remaining())
      throw InputError(file_.string() + ": truncated or corrupt native map: " + what + " needs " +
                       std::to_string(n) + " bytes at offset " + std::to_string(pos_) + ", " +
                       std::to_string(remaining()) + " left");
  }
  template <class T>
  T get(const char* what) {
    need(sizeof(T), what);
    char b[sizeof(T)];
    std::memcpy(b, bytes_.data() + pos_, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
    pos_ += sizeof(T);
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
  std::string getBytes(std::size_t n, const char* what) {
    need(n, what);
    std::string s = bytes_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::string getString(const char* what) { return getBytes(get<std::uint32_t>(what), what); }
  template <class T>
  void getArray(std::vector<T>& values, const char* what) {
    need(values.size() * sizeof(T), what);
    if constexpr (std::endian::native == std::endian::little) {
      std::memcpy(values.data(), bytes_.data() + pos_, values.size() * sizeof(T));
      pos_ += values.size() * sizeof(T);
    } else {
      for (T& v : values) v = get<T>(what);
    }
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(file_.string() + ": corrupt native map: " + why);
  }

 private:
  const std::string& bytes_;
  std::size_t end_;
  const fs::path& file_;
  std::size_t pos_ = 0;
};

std::string encode(const TerrainMap& map) {
  const GridGeometry& g = map.geometry();
  std::vector<std::string> floats, labels;
  for (const std::string& name : map.layerNames())
    (map.hasFloatLayer(name) ? floats : labels).push_back(name);

  Writer w;
  w.bytes().append(kMagic, sizeof kMagic);
  w.put(kNativeMapVersion);
  w.put(std::int32_t(g.nx()));
  w.put(std::int32_t(g.ny()));
  w.put(std::uint32_t(floats.size()));
  w.put(std::uint32_t(labels.size()));
  w.put(std::uint32_t(map.crsWkt().size()));
  w.put(g.origin().x());
  w.put(g.origin().y());
  w.put(g.resolution());
  w.bytes() += map.crsWkt();
  for (const std::string& name : floats) {
    w.putString(name);
    w.putArray(map.floatLayer(name).data());
  }
  for (const std::string& name : labels) {
    const LabelLayer& layer = map.labelLayer(name);
    w.putString(name);
    w.put(std::uint32_t(layer.legend.size()));
    for (const std::string& entry : layer.legend) w.putString(entry);
    w.putArray(layer.data());
  }
  w.put(crc32(w.bytes().data(), w.bytes().size()));
  return std::move(w.bytes());
}

std::string readWholeFile(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(file.string() + ": no such file");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) throw InputError(file.string() + ": cannot read: " + ec.message());
  std::ifstream in(file, std::ios::binary);
  std::string bytes(size, '\0');
  if (!in.read(bytes.data(), std::streamsize(size)))
    throw InputError(file.string() + ": cannot read " + std::to_string(size) + " bytes");
  return bytes;
}

// Magic, version and CRC first: after them the rest is known to be what a writer wrote.
void checkFraming(const std::string& bytes, const fs::path& file) {
  const std::string where = file.string() + ": ";
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw InputError(where + "not a TerrainPlanner native map (bad magic)");
  if (bytes.size() < kHeaderBytes + kCrcBytes)
    throw InputError(where + "truncated native map (" + std::to_string(bytes.size()) +
                     " bytes, the header alone is " + std::to_string(kHeaderBytes) + ")");
  Reader r(bytes, bytes.size(), file);
  r.get<std::uint64_t>("magic");
  const auto version = r.get<std::uint32_t>("version");
  if (version != kNativeMapVersion)
    throw InputError(where + "native map format version " + std::to_string(version) +
                     " is not supported (this build reads version " +
                     std::to_string(kNativeMapVersion) + ")");
  const std::size_t body = bytes.size() - kCrcBytes;
  std::uint32_t stored = 0;
  for (int i = 3; i >= 0; --i) stored = (stored << 8) | std::uint8_t(bytes[body + i]);
  if (crc32(bytes.data(), body) != stored)
    throw InputError(where + "CRC mismatch: the native map is corrupted or truncated");
}

TerrainMap decode(const std::string& bytes, const fs::path& file) {
  checkFraming(bytes, file);
  Reader r(bytes, bytes.size() - kCrcBytes, file);
  r.get<std::uint64_t>("magic");
  r.get<std::uint32_t>("version");
  const auto nx = r.get<std::int32_t>("nx");
  const auto ny = r.get<std::int32_t>("ny");
  const auto n_floats = r.get<std::uint32_t>("float layer count");
  const auto n_labels = r.get<std::uint32_t>("label layer count");
  const auto crs_bytes = r.get<std::uint32_t>("CRS length");
  const auto ox = r.get<double>("origin x");
  const auto oy = r.get<double>("origin y");
  const auto res = r.get<double>("resolution");
  if (nx <= 0 || ny <= 0) r.fail("grid size " + std::to_string(nx) + " x " + std::to_string(ny));
  std::string crs = r.getBytes(crs_bytes, "CRS");

  TerrainMap map = [&] {
    try {
      return TerrainMap(GridGeometry({ox, oy}, res, nx, ny));
    } catch (const InputError& e) {
      r.fail(e.what());
    }
  }();
  map.setCrsWkt(std::move(crs));
  const std::size_t cells = map.geometry().cellCount();
  std::set<std::string> seen;
  auto layerName = [&](const char* what) {
    std::string name = r.getString(what);
    if (name.empty() || !seen.insert(name).second) r.fail("empty or repeated layer name");
    return name;
  };
  for (std::uint32_t i = 0; i < n_floats; ++i) {
    const std::string name = layerName("float layer name");
    r.need(cells * sizeof(float), "float layer data");  // before the allocation
    r.getArray(map.addFloatLayer(name).data(), "float layer data");
  }
  for (std::uint32_t i = 0; i < n_labels; ++i) {
    const std::string name = layerName("label layer name");
    const auto n_legend = r.get<std::uint32_t>("legend size");
    r.need(std::size_t(n_legend) * sizeof(std::uint32_t), "legend");
    std::vector<std::string> legend(n_legend);
    for (std::string& entry : legend) entry = r.getString("legend entry");
    r.need(cells * sizeof(std::int32_t), "label layer data");
    LabelLayer& layer = map.addLabelLayer(name);
    layer.legend = std::move(legend);
    r.getArray(layer.data(), "label layer data");
  }
  if (r.remaining() != 0)
    r.fail(std::to_string(r.remaining()) + " unexpected bytes before the CRC");
  return map;
}

}  // namespace

void writeNativeMap(const TerrainMap& map, const fs::path& file) {
  writeFileAtomically(file, encode(map));
}

TerrainMap readNativeMap(const fs::path& file) { return decode(readWholeFile(file), file); }

}  // namespace tp
