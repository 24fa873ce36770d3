// Checks heightmap image decoding against OpenCV's PNG encoder as the reference: 8- and 16-bit
// grey images round-trip pixel for pixel, colour images become grey, and bytes that are not an
// image fail with the given name in the message.
#include "stride/sim/heightmap_image.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace stride::sim {
namespace {

std::vector<std::uint8_t> encodePng(const cv::Mat& image) {
  std::vector<std::uint8_t> bytes;
  EXPECT_TRUE(cv::imencode(".png", image, bytes));
  return bytes;
}

TEST(HeightmapImage, Grey8And16BitRoundTrip) {
  cv::Mat grey8(5, 7, CV_8U), grey16(3, 4, CV_16U);
  for (int r = 0; r < grey8.rows; ++r)
    for (int c = 0; c < grey8.cols; ++c) grey8.at<std::uint8_t>(r, c) = (r * 37 + c * 11) % 256;
  for (int r = 0; r < grey16.rows; ++r)
    for (int c = 0; c < grey16.cols; ++c) grey16.at<std::uint16_t>(r, c) = r * 20000 + c * 1234;
  const HeightmapImage a = decodeHeightmapImage(encodePng(grey8), "a.png");
  ASSERT_EQ(a.rows, 5);
  ASSERT_EQ(a.cols, 7);
  EXPECT_EQ(a.bit_depth, 8);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 7; ++c) EXPECT_EQ(a.pixels[r * 7 + c], grey8.at<std::uint8_t>(r, c));
  const HeightmapImage b = decodeHeightmapImage(encodePng(grey16), "b.png");
  ASSERT_EQ(b.rows, 3);
  ASSERT_EQ(b.cols, 4);
  EXPECT_EQ(b.bit_depth, 16);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(b.pixels[r * 4 + c], grey16.at<std::uint16_t>(r, c));
}

TEST(HeightmapImage, ColourBecomesGrey) {
  const cv::Mat colour(2, 2, CV_8UC3, cv::Scalar(90, 90, 90));
  const HeightmapImage a = decodeHeightmapImage(encodePng(colour), "c.png");
  ASSERT_EQ(a.pixels.size(), 4u);
  for (auto p : a.pixels) EXPECT_EQ(p, 90);
}

TEST(HeightmapImage, GarbageNamesTheFile) {
  const std::vector<std::uint8_t> junk = {1, 2, 3, 4, 5};
  try {
    decodeHeightmapImage(junk, "junk.png");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("junk.png"), std::string::npos);
  }
}

TEST(HeightmapImage, HugeDimensionsAreRefusedBeforeAnythingIsAllocated) {
  // 70 bytes (made with Python's zlib): a 16-bit grey IHDR of 100000 x 100000 pixels, a short
  // IDAT. Decoding it used to allocate and zero 20 GB before libpng found the data missing.
  const std::vector<std::uint8_t> png = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x01, 0x86, 0xa0, 0x00, 0x01, 0x86, 0xa0, 0x10, 0x00, 0x00, 0x00,
      0x00, 0xdd, 0xa9, 0x88, 0x57, 0x00, 0x00, 0x00, 0x0b, 0x49, 0x44, 0x41, 0x54, 0x78,
      0x9c, 0x63, 0x60, 0x80, 0x01, 0x00, 0x00, 0x0a, 0x00, 0x01, 0x7f, 0x80, 0x74, 0x5e,
      0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  try {
    decodeHeightmapImage(png, "huge.png");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("huge.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("100000 x 100000 pixels exceeds the limit"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace stride::sim
