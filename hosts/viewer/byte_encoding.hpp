#pragma once

#include <string>
#include <string_view>

namespace tp::viewer {

// RFC 4648 base64 with padding: how export-html carries binary data inside the HTML.
std::string base64Encode(std::string_view bytes);
std::string base64Decode(std::string_view text);  // throws InputError on a bad character

// A gzip member (RFC 1952; zlib), which the browser's DecompressionStream("gzip") reads.
std::string gzipCompress(std::string_view bytes);
std::string gzipDecompress(std::string_view gz);  // throws InputError on corrupt data

}  // namespace tp::viewer
