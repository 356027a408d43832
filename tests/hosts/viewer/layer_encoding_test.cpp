#include "layer_encoding.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tp/diagnostics.hpp"

namespace tp::viewer {
namespace {

std::uint16_t codeAt(const EncodedLayer& e, std::size_t i) {
  return std::uint16_t(e.bytes[2 * i] | (e.bytes[2 * i + 1] << 8));
}

TEST(LayerEncoding, QuantisationErrorIsAtMostHalfAStep) {
  FloatLayer layer(37, 23, 0.0f);
  for (std::size_t i = 0; i < layer.data().size(); ++i)
    layer.data()[i] = float(-3.25 + 7.5 * std::sin(0.37 * double(i)) * std::sin(0.11 * double(i)));
  const EncodedLayer e = encodeFloatLayer(layer, 1);
  ASSERT_EQ(e.dtype, "uint16");
  ASSERT_EQ(e.bytes.size(), layer.data().size() * 2);
  const double step = (e.max - e.min) / kMaxFinite;
  double worst = 0;
  for (std::size_t i = 0; i < layer.data().size(); ++i)
    worst = std::max(worst, std::abs(decodeFloat(e, codeAt(e, i)) - layer.data()[i]));
  EXPECT_LE(worst, 0.5 * step * (1 + 1e-9));
  EXPECT_GT(worst, 0.0);  // it is a quantisation: a lossless result would mean no rounding
}

TEST(LayerEncoding, RangeEndsAreExactAndSpecialValuesHaveTheirCodes) {
  FloatLayer layer(5, 1, 0.0f);
  layer.data() = {2.0f, kUnknown, std::numeric_limits<float>::infinity(),
                  -std::numeric_limits<float>::infinity(), 10.0f};
  const EncodedLayer e = encodeFloatLayer(layer, 1);
  EXPECT_EQ(e.min, 2.0);
  EXPECT_EQ(e.max, 10.0);
  EXPECT_EQ(codeAt(e, 0), 0);
  EXPECT_EQ(codeAt(e, 1), kCodeUnknown);
  EXPECT_EQ(codeAt(e, 2), kCodePlusInfinity);
  EXPECT_EQ(codeAt(e, 3), kCodeMinusInfinity);
  EXPECT_EQ(codeAt(e, 4), kMaxFinite);
  EXPECT_DOUBLE_EQ(decodeFloat(e, kMaxFinite), 10.0);
  EXPECT_TRUE(std::isnan(decodeFloat(e, kCodeUnknown)));
  EXPECT_EQ(decodeFloat(e, kCodePlusInfinity), std::numeric_limits<double>::infinity());
  EXPECT_EQ(e.unknown_cells, 1u);
  EXPECT_EQ(e.plus_infinite_cells, 1u);
  EXPECT_EQ(e.minus_infinite_cells, 1u);
}

TEST(LayerEncoding, BytesAreLittleEndian) {
  FloatLayer layer(2, 1, 0.0f);
  layer.data() = {0.0f, float(kMaxFinite)};  // scale 1: the code is the value
  const EncodedLayer e = encodeFloatLayer(layer, 1);
  EXPECT_DOUBLE_EQ(e.scale, 1.0);
  EXPECT_EQ(e.bytes[2], kMaxFinite & 0xff);
  EXPECT_EQ(e.bytes[3], kMaxFinite >> 8);
}

TEST(LayerEncoding, ConstantAndEmptyLayersDecodeExactly) {
  const EncodedLayer c = encodeFloatLayer(FloatLayer(3, 3, 4.5f), 1);
  EXPECT_EQ(c.scale, 0.0);
  EXPECT_EQ(decodeFloat(c, codeAt(c, 4)), 4.5);
  const EncodedLayer u = encodeFloatLayer(FloatLayer(3, 3, kUnknown), 1);
  EXPECT_EQ(u.unknown_cells, 9u);
  EXPECT_EQ(u.min, 0.0);
  EXPECT_EQ(u.max, 0.0);
}

TEST(LayerEncoding, LabelsTakeOneByteUpTo254Classes) {
  LabelLayer labels(3, 1);
  labels.legend = {"sand", "loam", "clay"};
  labels.data() = {2, kUnknownLabel, 0};
  const EncodedLayer e = encodeLabelLayer(labels, 1);
  EXPECT_EQ(e.dtype, "uint8");
  EXPECT_EQ(e.bytes, (std::vector<std::uint8_t>{2, kLabelUnknown8, 0}));
  EXPECT_EQ(e.unknown_cells, 1u);

  labels.legend.resize(300, "x");
  labels.data() = {299, kUnknownLabel, 7};
  const EncodedLayer wide = encodeLabelLayer(labels, 1);
  EXPECT_EQ(wide.dtype, "uint16");
  EXPECT_EQ(codeAt(wide, 0), 299);
  EXPECT_EQ(codeAt(wide, 1), kCodeUnknown);
  EXPECT_EQ(codeAt(wide, 2), 7);
}

TEST(LayerEncoding, StrideKeepsEveryNthCellAndItsGeometry) {
  FloatLayer layer(5, 3, 0.0f);
  for (int iy = 0; iy < 3; ++iy)
    for (int ix = 0; ix < 5; ++ix) layer(ix, iy) = float(10 * iy + ix);
  const EncodedLayer e = encodeFloatLayer(layer, 2);
  ASSERT_EQ(e.nx, 3);
  ASSERT_EQ(e.ny, 2);
  const double expected[] = {0, 2, 4, 20, 22, 24};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(decodeFloat(e, codeAt(e, i)), expected[i], 1e-3);

  const GridGeometry g({-1.0, 2.0}, 0.1, 5, 3);
  const GridGeometry s = storedGeometry(g, 2);
  EXPECT_EQ(s.nx(), 3);
  EXPECT_EQ(s.ny(), 2);
  EXPECT_DOUBLE_EQ(s.resolution(), 0.2);
  EXPECT_EQ(s.origin(), g.origin());
}

TEST(LayerEncoding, StrideKeepsTheStoredSideWithinTheLimit) {
  EXPECT_EQ(viewStride(1024, 1024, 2048), 1);
  EXPECT_EQ(viewStride(2048, 100, 2048), 1);
  EXPECT_EQ(viewStride(2049, 100, 2048), 2);
  EXPECT_EQ(viewStride(100, 8192, 2048), 4);
  EXPECT_THROW(viewStride(10, 10, 0), InputError);
}

}  // namespace
}  // namespace tp::viewer
