#include "pcd_header.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "tp/diagnostics.hpp"

namespace tp::perception {

namespace {

constexpr std::array<std::string_view, 10> kEntries = {
    "VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
constexpr std::array<bool, 10> kOptional = {false, false, false, false, true,
                                            false, false, true,  false, false};
constexpr std::size_t kMaxHeaderBytes = std::size_t(1) << 20;
// LZF emits at most 264 bytes for its longest token, a 3-byte back reference.
constexpr std::uint64_t kMaxLzfRatio = 88;

std::string entryList() {
  std::string s;
  for (std::size_t i = 0; i < kEntries.size(); ++i)
    s += std::string(i ? " " : "") + (kOptional[i] ? "[" : "") + std::string(kEntries[i]) +
         (kOptional[i] ? "]" : "");
  return s;
}

// Parses the header lines of one file; every problem names the file and the line.
class HeaderParser {
 public:
  explicit HeaderParser(std::string file) : file_(std::move(file)) {}

  PcdHeader parse() {
    const std::uint64_t file_bytes = fileBytes();
    std::ifstream in(file_, std::ios::binary);
    std::string text(std::size_t(std::min<std::uint64_t>(file_bytes, kMaxHeaderBytes)), '\0');
    if (!in || !in.read(text.data(), std::streamsize(text.size())))
      throw InputError(file_ + ": cannot read the PCD file");
    std::size_t at = 0;
    while (next_ < kEntries.size() && at < text.size()) {
      const std::size_t end = std::min(text.find('\n', at), text.size());
      ++line_;
      parseLine(std::string_view(text).substr(at, end - at));
      at = std::min(end + 1, text.size());
    }
    if (next_ < kEntries.size())
      fail("no DATA line" +
           std::string(text.size() == kMaxHeaderBytes
                           ? " in the first " + std::to_string(kMaxHeaderBytes) + " bytes"
                           : ""));
    if (at == text.size() && text.size() < file_bytes && text.back() != '\n')
      fail("a header longer than " + std::to_string(kMaxHeaderBytes) + " bytes");
    h_.data_offset = at;
    checkData(in, file_bytes);
    checkPclStopsAtData(in);
    return h_;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file_ + ":" + std::to_string(line_) + ": corrupt PCD header: " + what);
  }

  std::uint64_t fileBytes() const {
    std::error_code ec;
    const std::uint64_t n = std::filesystem::file_size(file_, ec);
    if (ec) throw InputError(file_ + ": cannot read the PCD file (" + ec.message() + ")");
    return n;
  }

  void parseLine(std::string_view line) {
    if (line.empty()) return;
    if (line.back() == '\r') line.remove_suffix(1);  // CRLF, which PCL reads too
    if (line.empty()) fail("a line of a carriage return only (PCL ends the header there)");
    if (line.front() == '#') return;
    for (const char c : line)
      if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f)
        fail("a control character in a header line");
    tokens_.clear();
    for (std::size_t i = 0; i < line.size();) {
      const std::size_t j = std::min(line.find_first_of(" \t", i), line.size());
      if (j > i) tokens_.push_back(line.substr(i, j - i));
      i = j + 1;
    }
    if (line.front() == ' ' || line.front() == '\t') fail("a header line starts with a blank");
    enter(tokens_.front());
  }

  // Checks the entry's place in the fixed order, then parses its values.
  void enter(std::string_view key) {
    const auto it = std::find(kEntries.begin(), kEntries.end(), key);
    if (it == kEntries.end())
      fail("unknown entry '" + std::string(key) + "' (a v0.7 header is " + entryList() + ")");
    const std::size_t p = std::size_t(it - kEntries.begin());
    if (p < next_)
      fail("'" + std::string(key) + "' repeated or out of order (a v0.7 header is " + entryList() +
           ")");
    for (std::size_t q = next_; q < p; ++q)
      if (!kOptional[q])
        fail("'" + std::string(kEntries[q]) + "' is missing before '" + std::string(key) + "'");
    next_ = p + 1;
    values(p);
  }

  void values(std::size_t entry) {
    switch (entry) {
      case 0:
        return version();
      case 1:
        return fieldNames();
      case 2:
        return perField([&](PcdHeader::Field& f, std::string_view v) { size(f, v); });
      case 3:
        return perField([&](PcdHeader::Field& f, std::string_view v) { type(f, v); });
      case 4:
        return perField([&](PcdHeader::Field& f, std::string_view v) { count(f, v); });
      case 5:
        h_.width = dimension(std::uint32_t(-1));
        return;
      case 6:
        h_.height = dimension(std::uint32_t(-1));
        return;
      case 7:
        return viewpoint();
      case 8:
        return points();
      default:
        return data();
    }
  }

  void version() {
    if (tokens_.size() != 2 || (tokens_[1] != "0.7" && tokens_[1] != ".7"))
      fail("VERSION must be 0.7 (older PCD versions are not read)");
  }

  void fieldNames() {
    if (tokens_.size() < 2) fail("FIELDS names no field");
    for (std::size_t i = 1; i < tokens_.size(); ++i) h_.fields.push_back({std::string(tokens_[i])});
  }

  template <class F>
  void perField(F&& set) {
    if (tokens_.size() - 1 != h_.fields.size())
      fail(std::string(tokens_[0]) + " has " + std::to_string(tokens_.size() - 1) + " values for " +
           std::to_string(h_.fields.size()) + " FIELDS");
    for (std::size_t i = 0; i < h_.fields.size(); ++i) set(h_.fields[i], tokens_[i + 1]);
    if (tokens_[0] != "SIZE") layOut();  // after TYPE, and again after COUNT when given
  }

  void size(PcdHeader::Field& f, std::string_view v) {
    f.size = unsigned(number(v, 8));
    if (f.size != 1 && f.size != 2 && f.size != 4 && f.size != 8)
      fail("SIZE of '" + f.name + "' is " + std::string(v) + " (1, 2, 4 or 8 bytes)");
  }

  void type(PcdHeader::Field& f, std::string_view v) {
    if (v != "I" && v != "U" && v != "F")
      fail("TYPE of '" + f.name + "' is '" + std::string(v) + "' (I, U or F)");
    f.type = v[0];
    if (f.type == 'F' && f.size != 4 && f.size != 8)
      fail("'" + f.name + "' is a float of " + std::to_string(f.size) + " bytes (4 or 8)");
  }

  void count(PcdHeader::Field& f, std::string_view v) {
    f.count = std::uint32_t(number(v, kMaxPcdDataBytes));
    if (f.count == 0) fail("COUNT of '" + f.name + "' is 0 (at least 1)");
  }

  void layOut() {
    h_.point_step = 0;
    for (PcdHeader::Field& f : h_.fields) {
      f.offset = h_.point_step;
      h_.point_step += std::uint64_t(f.size) * f.count;
      if (h_.point_step > kMaxPcdDataBytes)
        fail("a point of more than " + std::to_string(kMaxPcdDataBytes) + " bytes");
    }
  }

  std::uint64_t dimension(std::uint64_t max) {
    if (tokens_.size() != 2) fail(std::string(tokens_[0]) + " takes one value");
    return number(tokens_[1], max);
  }

  void viewpoint() {
    if (tokens_.size() != 8) fail("VIEWPOINT takes 7 values (tx ty tz qw qx qy qz)");
    for (std::size_t i = 0; i < 7; ++i) {
      double v = 0;
      const std::string_view t = tokens_[i + 1];
      const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
      if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v))
        fail("VIEWPOINT value '" + std::string(t) + "' is not a finite number");
      h_.viewpoint[i] = v;
    }
  }

  void points() {
    h_.points = dimension(std::uint64_t(-1));
    if (h_.points != h_.width * h_.height)  // both < 2^32: no overflow
      fail("POINTS " + std::to_string(h_.points) + " is not WIDTH x HEIGHT = " +
           std::to_string(h_.width) + " x " + std::to_string(h_.height));
    if (h_.point_step != 0 && h_.points > kMaxPcdDataBytes / h_.point_step)
      fail(std::to_string(h_.points) + " points of " + std::to_string(h_.point_step) +
           " bytes are more than " + std::to_string(kMaxPcdDataBytes) + " bytes (the limit)");
  }

  void data() {
    if (tokens_.size() != 2) fail("DATA takes one value (ascii, binary or binary_compressed)");
    if (tokens_[1] == "ascii")
      h_.encoding = PcdHeader::Encoding::kAscii;
    else if (tokens_[1] == "binary")
      h_.encoding = PcdHeader::Encoding::kBinary;
    else if (tokens_[1] == "binary_compressed")
      h_.encoding = PcdHeader::Encoding::kBinaryCompressed;
    else
      fail("DATA is '" + std::string(tokens_[1]) + "' (ascii, binary or binary_compressed)");
  }

  std::uint64_t number(std::string_view t, std::uint64_t max) const {
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size() || v > max)
      fail(std::string(tokens_[0]) + " value '" + std::string(t) + "' is not an integer in [0, " +
           std::to_string(max) + "]");
    return v;
  }

  // What the header claims must fit in what follows it.
  void checkData(std::ifstream& in, std::uint64_t file_bytes) const {
    const std::uint64_t left = file_bytes - h_.data_offset;
    const std::uint64_t bytes = h_.points * h_.point_step;
    switch (h_.encoding) {
      case PcdHeader::Encoding::kBinary:
        if (left < bytes) truncated(std::to_string(left) + " data bytes for " + claim());
        return;
      case PcdHeader::Encoding::kBinaryCompressed:
        return checkCompressed(in, left, bytes);
      case PcdHeader::Encoding::kAscii: {
        std::uint64_t values = 0;
        for (const PcdHeader::Field& f : h_.fields) values += f.count;
        if (2 * h_.points * values > left + 1)  // a value is a character and a blank at least
          truncated(std::to_string(left) + " characters for " + claim());
        return;
      }
    }
  }

  void checkCompressed(std::ifstream& in, std::uint64_t left, std::uint64_t bytes) const {
    if (left < 8) truncated("no compressed block sizes after DATA");
    std::uint32_t sizes[2];
    in.clear();
    if (!in.seekg(std::streamoff(h_.data_offset)) ||
        !in.read(reinterpret_cast<char*>(sizes), sizeof sizes))
      throw InputError(file_ + ": cannot read the PCD file");
    const std::uint64_t packed = sizes[0], unpacked = sizes[1];
    if (unpacked != bytes)
      truncated("its compressed block unpacks to " + std::to_string(unpacked) + " bytes, not the " +
                std::to_string(bytes) + " of " + claim());
    if (packed > left - 8)
      truncated("its compressed block of " + std::to_string(packed) + " bytes has " +
                std::to_string(left - 8) + " in the file");
    if (unpacked > kMaxLzfRatio * packed)
      truncated("a compressed block of " + std::to_string(packed) + " bytes cannot unpack to " +
                std::to_string(unpacked));
  }

  // pcl::PCDReader::readHeader (PCL 1.13) does not stop at DATA: it goes on reading lines,
  // skipping empty ones and comments, as long as a line begins with an entry's name (as a
  // prefix: "FIELDSX" counts), and then re-lays the cloud out from the data (found by the PCD
  // fuzzer: binary data starting with "COLUMNS" made it use freed memory). Data that begins
  // like that is refused.
  void checkPclStopsAtData(std::ifstream& in) const {
    static constexpr std::array<std::string_view, 11> kPclEntries = {
        "VERSION", "FIELDS", "COLUMNS",   "SIZE",   "TYPE", "COUNT",
        "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
    in.clear();
    in.seekg(std::streamoff(h_.data_offset));
    std::string line;
    for (std::size_t n = 1; std::getline(in, line); ++n) {
      if (line.empty()) continue;
      const auto first = std::find_if(line.begin(), line.end(), [](char c) {
        return !(c == ' ' || (c >= '\t' && c <= '\r'));  // what operator>> skips
      });
      if (first == line.end()) return;  // blanks only: PCL stops here
      if (*first == '#') continue;
      const std::string_view word(&*first, std::size_t(line.end() - first));
      for (const std::string_view e : kPclEntries)
        if (word.substr(0, e.size()) == e)
          throw InputError(file_ + ": corrupt PCD data: line " + std::to_string(n) +
                           " after DATA begins with '" + std::string(e) +
                           "', which PCL would read as a header line");
      return;
    }
  }

  std::string claim() const {
    return std::to_string(h_.points) + " points of " + std::to_string(h_.point_step) + " bytes";
  }

  [[noreturn]] void truncated(const std::string& what) const {
    throw InputError(file_ + ": truncated or corrupt PCD data (" + what + ")");
  }

  std::string file_;
  std::size_t line_ = 0, next_ = 0;
  std::vector<std::string_view> tokens_;
  PcdHeader h_;
};

}  // namespace

PcdHeader readPcdHeader(const std::string& file) { return HeaderParser(file).parse(); }

}  // namespace tp::perception
