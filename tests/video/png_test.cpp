// The PNG codec (video/png.h) against OpenCV's imgcodecs, which it replaced in the library: the
// same bytes written (so models keep theirs) and the same pixels read, for the image types the
// library writes; and one-line errors for what is not a PNG.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "video/png.h"

namespace vox::video {
namespace {

// A picture with edges, gradients and flat runs, so each of zlib's paths is taken.
cv::Mat Picture(int w, int h, int type) {
  cv::Mat m(h, w, type);
  cv::RNG rng(7);
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  cv::rectangle(m, cv::Rect(w / 4, h / 4, w / 2, h / 3), cv::Scalar(20, 200, 90, 255), cv::FILLED);
  cv::circle(m, cv::Point(w / 2, h / 2), h / 5, cv::Scalar(250, 10, 128, 40), 3, cv::LINE_AA);
  return m;
}

// PNG's chunk CRC (ISO 3309, as the PNG spec's sample code computes it), to forge a header.
uint32_t Crc32(const uint8_t* p, std::size_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}

TEST(Png, WritesTheBytesOpenCvWrites) {
  for (int type : {CV_8UC1, CV_8UC3, CV_8UC4})
    for (auto [w, h] : {std::pair{1, 1}, std::pair{3, 2}, std::pair{360, 288}, std::pair{641, 17}}) {
      const cv::Mat m = Picture(w, h, type);
      std::vector<uint8_t> want;
      ASSERT_TRUE(cv::imencode(".png", m, want));
      EXPECT_EQ(EncodePng(m), want) << "type " << type << " " << w << "x" << h;
    }
}

TEST(Png, ReadsThePixelsOpenCvReads) {
  const cv::Mat bgr = Picture(97, 61, CV_8UC3);
  const std::vector<uint8_t> png = EncodePng(bgr);
  const cv::Mat got = DecodePng(png);
  ASSERT_EQ(got.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(got, bgr, cv::NORM_INF), 0);
  // A grey file (from OpenCV's encoder) comes back as three equal channels, as IMREAD_COLOR reads it.
  std::vector<uint8_t> grey_png;
  ASSERT_TRUE(cv::imencode(".png", Picture(40, 30, CV_8UC1), grey_png));
  EXPECT_EQ(cv::norm(DecodePng(grey_png), cv::imdecode(grey_png, cv::IMREAD_COLOR), cv::NORM_INF), 0);
}

TEST(Png, WhatIsNotAPngIsAnErrorThatSaysSo) {
  const std::vector<uint8_t> text = {'n', 'o', 't', ' ', 'a', ' ', 'p', 'n', 'g'};
  EXPECT_THROW(DecodePng(text), Error);
  EXPECT_THROW(DecodePng({}), Error);
  std::vector<uint8_t> cut = EncodePng(Picture(64, 64, CV_8UC3));
  cut.resize(cut.size() / 2);
  try {
    DecodePng(cut);
    FAIL() << "a truncated PNG decoded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("PNG"), std::string::npos) << e.what();
  }
  // A header that claims 100000 pixels a side is refused before anything is allocated.
  std::vector<uint8_t> huge = EncodePng(Picture(2, 2, CV_8UC3));
  huge[16] = 0, huge[17] = 1, huge[18] = 0x86, huge[19] = 0xA0;  // IHDR width, big-endian
  const uint32_t crc = Crc32(huge.data() + 12, 17);               // "IHDR" and its 13 bytes
  for (int i = 0; i < 4; ++i) huge[29 + i] = static_cast<uint8_t>(crc >> (24 - 8 * i));
  try {
    DecodePng(huge);
    FAIL() << "a 100000-pixel-wide header decoded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("16384"), std::string::npos) << e.what();
  }
  EXPECT_THROW(EncodePng(cv::Mat()), Error);
  EXPECT_THROW(EncodePng(cv::Mat(4, 4, CV_32FC1, cv::Scalar(0))), Error);
}

}  // namespace
}  // namespace vox::video
