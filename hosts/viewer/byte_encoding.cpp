#include "byte_encoding.hpp"

#include <zlib.h>

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/binary_from_base64.hpp>
#include <boost/archive/iterators/transform_width.hpp>

#include "tp/diagnostics.hpp"

namespace tp::viewer {

namespace iterators = boost::archive::iterators;

std::string base64Encode(std::string_view bytes) {
  using Encoder = iterators::base64_from_binary<iterators::transform_width<const char*, 6, 8>>;
  std::string text(Encoder(bytes.data()), Encoder(bytes.data() + bytes.size()));
  text.append((3 - bytes.size() % 3) % 3, '=');
  return text;
}

std::string base64Decode(std::string_view text) {
  using Decoder = iterators::transform_width<iterators::binary_from_base64<const char*>, 8, 6>;
  std::size_t padding = 0;
  while (padding < 2 && padding < text.size() && text[text.size() - 1 - padding] == '=') ++padding;
  const std::string_view body = text.substr(0, text.size() - padding);
  try {
    std::string bytes(Decoder(body.data()), Decoder(body.data() + body.size()));
    // The decoder turns the trailing bits of a padded group into one byte too many.
    bytes.resize(body.size() * 3 / 4);
    return bytes;
  } catch (const std::exception& e) {
    throw InputError(std::string("base64: ") + e.what());
  }
}

namespace {

constexpr int kGzipWindow = 15 + 16;  // zlib's way of asking for a gzip header and trailer

std::string run(z_stream& z, int (*step)(z_streamp, int), int flush, std::string_view in) {
  std::string out;
  char buffer[1 << 16];
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z.avail_in = uInt(in.size());
  int rc = Z_OK;
  do {
    z.next_out = reinterpret_cast<Bytef*>(buffer);
    z.avail_out = sizeof buffer;
    rc = step(&z, flush);
    if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR)
      throw InputError(std::string("gzip: ") + (z.msg ? z.msg : "corrupt data"));
    out.append(buffer, sizeof buffer - z.avail_out);
  } while (rc != Z_STREAM_END && (z.avail_in > 0 || z.avail_out == 0));
  if (rc != Z_STREAM_END) throw InputError("gzip: truncated data");
  return out;
}

}  // namespace

std::string gzipCompress(std::string_view bytes) {
  z_stream z{};
  if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, kGzipWindow, 8, Z_DEFAULT_STRATEGY) !=
      Z_OK)
    throw InputError("gzip: cannot start zlib");
  try {
    std::string out = run(z, deflate, Z_FINISH, bytes);
    deflateEnd(&z);
    return out;
  } catch (...) {
    deflateEnd(&z);
    throw;
  }
}

std::string gzipDecompress(std::string_view gz) {
  z_stream z{};
  if (inflateInit2(&z, kGzipWindow) != Z_OK) throw InputError("gzip: cannot start zlib");
  try {
    std::string out = run(z, inflate, Z_NO_FLUSH, gz);
    inflateEnd(&z);
    return out;
  } catch (...) {
    inflateEnd(&z);
    throw;
  }
}

}  // namespace tp::viewer
