#include "byte_encoding.hpp"

#include <gtest/gtest.h>

#include "tp/diagnostics.hpp"

namespace tp::viewer {
namespace {

TEST(ByteEncoding, Base64MatchesTheRfc4648Vectors) {
  const std::pair<const char*, const char*> vectors[] = {{"", ""},
                                                         {"f", "Zg=="},
                                                         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},
                                                         {"foob", "Zm9vYg=="},
                                                         {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, encoded] : vectors) {
    EXPECT_EQ(base64Encode(plain), encoded);
    EXPECT_EQ(base64Decode(encoded), plain);
  }
  EXPECT_THROW(base64Decode("Zm9v*g=="), InputError);
}

TEST(ByteEncoding, GzipRoundTripsEveryByteValue) {
  std::string bytes;
  for (int k = 0; k < 5000; ++k) bytes.push_back(char((k * 7919) & 0xff));
  const std::string gz = gzipCompress(bytes);
  ASSERT_GE(gz.size(), 18u);
  EXPECT_EQ(std::uint8_t(gz[0]), 0x1f);  // the gzip magic: a browser's DecompressionStream reads it
  EXPECT_EQ(std::uint8_t(gz[1]), 0x8b);
  EXPECT_EQ(gzipDecompress(gz), bytes);
  EXPECT_EQ(gzipDecompress(gzipCompress("")), "");
  EXPECT_EQ(base64Decode(base64Encode(bytes)), bytes);
}

TEST(ByteEncoding, CorruptOrTruncatedGzipIsAnError) {
  const std::string gz = gzipCompress(std::string(10000, 'x'));
  EXPECT_THROW(gzipDecompress(gz.substr(0, gz.size() / 2)), InputError);
  std::string bad = gz;
  bad[12] ^= 0x55;
  EXPECT_THROW(gzipDecompress(bad), InputError);
}

}  // namespace
}  // namespace tp::viewer
