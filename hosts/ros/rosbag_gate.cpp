#include "rosbag_gate.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tp/diagnostics.hpp"

namespace tp::ros1 {

namespace {

constexpr std::uint64_t kMaxChunkBytes = 256ull << 20;
constexpr std::uint64_t kMaxHeaderBytes = 1ull << 20;
const std::string kMagic = "#ROSBAG V2.0\n";

enum Op : std::uint8_t {
  kMessage = 0x02,
  kBagHeader = 0x03,
  kIndex = 0x04,
  kChunk = 0x05,
  kChunkInfo = 0x06,
  kConnection = 0x07
};

struct Record {
  std::uint64_t at = 0;  // offset of the record in its buffer
  std::map<std::string, std::string> fields;
  std::uint64_t data_at = 0, data_len = 0;
  std::uint8_t op = 0;
};

// Reads what the check needs at file offsets: record headers (at most 1 MiB each), connection
// data and index entries; never a message's data.
class Reader {
 public:
  Reader(const std::filesystem::path& file, std::uint64_t size)
      : in_(file, std::ios::binary), size_(size), where_(file.string()) {
    if (!in_) throw InputError(where_ + ": cannot open");
  }

  [[noreturn]] void fail(std::uint64_t at, const std::string& what) const {
    throw InputError(where_ + ": byte " + std::to_string(at) + ": " + what +
                     " (not a well-formed rosbag 2.0 file)");
  }

  std::uint64_t size() const { return size_; }

  std::string bytes(std::uint64_t at, std::uint64_t n) {
    if (at + n > size_) fail(at, "the file ends inside a record");
    std::string out(n, '\0');
    in_.seekg(std::streamoff(at));
    if (!in_.read(out.data(), std::streamsize(n))) fail(at, "cannot read");
    return out;
  }

  std::uint32_t u32(std::uint64_t at, std::uint64_t end) {
    if (at + 4 > end) fail(at, "a length runs past the end");
    const std::string b = bytes(at, 4);
    std::uint32_t v;
    std::memcpy(&v, b.data(), 4);
    return v;
  }

  // The fields of a header that spans [at, end).
  std::map<std::string, std::string> fields(std::uint64_t at, std::uint64_t end) {
    if (end - at > kMaxHeaderBytes)
      fail(at, "a header of " + std::to_string(end - at) + " bytes (at most 1 MiB)");
    const std::string h = bytes(at, end - at);
    std::map<std::string, std::string> out;
    for (std::uint64_t i = 0; i < h.size();) {
      if (i + 4 > h.size()) fail(at + i, "a header field's length runs past its header");
      std::uint32_t len;
      std::memcpy(&len, h.data() + i, 4);
      if (i + 4 + len > h.size())
        fail(at + i, "a header field of " + std::to_string(len) + " bytes runs past its header");
      const std::string f = h.substr(i + 4, len);
      const std::size_t eq = f.find('=');
      if (eq == std::string::npos || eq == 0) fail(at + i, "a header field without name=value");
      out[f.substr(0, eq)] = f.substr(eq + 1);
      i += 4 + len;
    }
    return out;
  }

  // The record at `at`, inside [at, end).
  Record record(std::uint64_t at, std::uint64_t end) {
    Record r;
    r.at = at;
    const std::uint64_t hlen = u32(at, end);
    if (at + 4 + hlen > end)
      fail(at, "a record header of " + std::to_string(hlen) + " bytes runs past the end");
    r.fields = fields(at + 4, at + 4 + hlen);
    const std::uint64_t dlen = u32(at + 4 + hlen, end);
    r.data_at = at + 8 + hlen;
    r.data_len = dlen;
    if (r.data_at + dlen > end)
      fail(at, "record data of " + std::to_string(dlen) + " bytes runs past the end");
    const auto op = r.fields.find("op");
    if (op == r.fields.end() || op->second.size() != 1) fail(at, "a record without a one-byte op");
    r.op = std::uint8_t(op->second[0]);
    return r;
  }

  void need(const Record& r, const char* name, std::size_t size) {
    const auto f = r.fields.find(name);
    if (f == r.fields.end())
      fail(r.at, std::string("a record of op ") + std::to_string(r.op) + " has no field " + name);
    if (size > 0 && f->second.size() != size)
      fail(r.at, std::string("field ") + name + " has " + std::to_string(f->second.size()) +
                     " bytes, not " + std::to_string(size));
  }

  std::uint64_t number(const Record& r, const char* name) {
    const std::string& v = r.fields.at(name);
    std::uint64_t x = 0;
    std::memcpy(&x, v.data(), v.size());
    return x;
  }

 private:
  std::ifstream in_;
  std::uint64_t size_;
  std::string where_;
};

// The records of an uncompressed chunk's data: connections and messages; their offsets.
std::set<std::uint64_t> checkChunkRecords(Reader& rd, const Record& chunk) {
  std::set<std::uint64_t> starts;
  std::uint64_t at = chunk.data_at;
  const std::uint64_t end = chunk.data_at + chunk.data_len;
  while (at < end) {
    const Record r = rd.record(at, end);
    if (r.op == kMessage) {
      rd.need(r, "conn", 4);
      rd.need(r, "time", 8);
    } else if (r.op == kConnection) {
      rd.need(r, "conn", 4);
      rd.need(r, "topic", 0);
      rd.fields(r.data_at, r.data_at + r.data_len);
    } else {
      rd.fail(at, "a chunk holds a record of op " + std::to_string(r.op));
    }
    starts.insert(at - chunk.data_at);
    at = r.data_at + r.data_len;
  }
  return starts;
}

struct ChunkSeen {
  std::uint64_t size = 0;
  std::optional<std::set<std::uint64_t>> record_starts;  // uncompressed chunks only
};

void checkIndex(Reader& rd, const Record& r, const std::optional<ChunkSeen>& chunk) {
  rd.need(r, "ver", 4);
  rd.need(r, "conn", 4);
  rd.need(r, "count", 4);
  if (rd.number(r, "ver") != 1)
    rd.fail(r.at, "index version " + std::to_string(rd.number(r, "ver")) + ", not 1");
  if (rd.number(r, "count") * 12 != r.data_len)
    rd.fail(r.at, "an index of " + std::to_string(rd.number(r, "count")) + " entries in " +
                      std::to_string(r.data_len) + " bytes (12 an entry)");
  if (!chunk) rd.fail(r.at, "an index record before any chunk");
  const std::string entries = rd.bytes(r.data_at, r.data_len);
  for (std::uint64_t e = 0; e < rd.number(r, "count"); ++e) {
    std::uint32_t offset;
    std::memcpy(&offset, entries.data() + 12 * e + 8, 4);
    if (std::uint64_t(offset) + 8 > chunk->size)
      rd.fail(r.at, "an index entry at offset " + std::to_string(offset) + " of a " +
                        std::to_string(chunk->size) + "-byte chunk");
    if (chunk->record_starts && !chunk->record_starts->count(offset))
      rd.fail(r.at, "an index entry at offset " + std::to_string(offset) +
                        ", where no record of its chunk starts");
  }
}

}  // namespace

void checkBagStructure(const std::filesystem::path& bag) {
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(bag, ec);
  if (ec) throw InputError(bag.string() + ": cannot read: " + ec.message());
  Reader rd(bag, size);
  if (size < kMagic.size() || rd.bytes(0, kMagic.size()) != kMagic)
    rd.fail(0, "the file does not start with '#ROSBAG V2.0'");
  std::set<std::uint64_t> starts, chunks;
  std::vector<Record> infos;
  std::optional<ChunkSeen> last_chunk;
  std::optional<std::uint64_t> index_pos;
  for (std::uint64_t at = kMagic.size(); at < size;) {
    const Record r = rd.record(at, size);
    starts.insert(at);
    switch (r.op) {
      case kBagHeader:
        rd.need(r, "index_pos", 8);
        rd.need(r, "conn_count", 4);
        rd.need(r, "chunk_count", 4);
        index_pos = rd.number(r, "index_pos");
        break;
      case kChunk: {
        rd.need(r, "compression", 0);
        rd.need(r, "size", 4);
        const std::string& c = r.fields.at("compression");
        ChunkSeen seen{rd.number(r, "size"), std::nullopt};
        if (c == "none") {
          if (seen.size != r.data_len)
            rd.fail(at, "an uncompressed chunk of " + std::to_string(r.data_len) +
                            " bytes says it holds " + std::to_string(seen.size));
          seen.record_starts = checkChunkRecords(rd, r);
        } else if (c == "bz2" || c == "lz4") {
          if (seen.size > kMaxChunkBytes)
            rd.fail(at, "a chunk that unpacks to " + std::to_string(seen.size) +
                            " bytes (at most 256 MiB)");
        } else {
          rd.fail(at, "chunk compression '" + c + "' (none, bz2 or lz4)");
        }
        chunks.insert(at);
        last_chunk = seen;
        break;
      }
      case kIndex:
        checkIndex(rd, r, last_chunk);
        break;
      case kConnection:
        rd.need(r, "conn", 4);
        rd.need(r, "topic", 0);
        rd.fields(r.data_at, r.data_at + r.data_len);
        break;
      case kChunkInfo:
        rd.need(r, "ver", 4);
        rd.need(r, "chunk_pos", 8);
        rd.need(r, "start_time", 8);
        rd.need(r, "end_time", 8);
        rd.need(r, "count", 4);
        if (rd.number(r, "count") * 8 != r.data_len)
          rd.fail(at, "chunk info of " + std::to_string(rd.number(r, "count")) +
                          " connections in " + std::to_string(r.data_len) + " bytes (8 each)");
        infos.push_back(r);
        break;
      case kMessage:
        rd.need(r, "conn", 4);
        rd.need(r, "time", 8);
        break;
      default:
        rd.fail(at, "a record of unknown op " + std::to_string(r.op));
    }
    at = r.data_at + r.data_len;
  }
  if (!index_pos) rd.fail(kMagic.size(), "no bag header record");
  if (*index_pos != 0 && !starts.count(*index_pos))  // 0: a bag left unindexed
    rd.fail(*index_pos, "the bag header's index_pos is not at a record");
  for (const Record& r : infos)
    if (!chunks.count(rd.number(r, "chunk_pos")))
      rd.fail(r.at, "chunk info pointing at byte " + std::to_string(rd.number(r, "chunk_pos")) +
                        ", where no chunk starts");
}

}  // namespace tp::ros1
