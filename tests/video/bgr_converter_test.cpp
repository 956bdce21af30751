// The BGR conversion keeps swscale's writes inside its buffer and writes every pixel: fuzz_video
// found heap corruption inside libavcodec after 2-pixel-wide frames, where swscale's SIMD overran
// the one spare row the BGR buffer had (swscale is not instrumented, so ASan saw only the damaged
// heap later), and the same fast path left the last w % 16 columns unwritten (854x480: 6 columns).
// A canary after each picture shows how far the converter writes, at narrow and ordinary sizes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/error.h"
#include "video/bgr_converter.h"

namespace vox::video {
namespace {

struct FrameFree {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};

std::unique_ptr<AVFrame, FrameFree> Uniform(AVPixelFormat format, int w, int h, std::uint8_t value) {
  std::unique_ptr<AVFrame, FrameFree> f(av_frame_alloc());
  f->format = format;
  f->width = w;
  f->height = h;
  if (av_frame_get_buffer(f.get(), 0) < 0) return nullptr;
  for (int p = 0; p < AV_NUM_DATA_POINTERS && f->buf[p]; ++p) std::memset(f->buf[p]->data, value, f->buf[p]->size);
  if (format == AV_PIX_FMT_YUV420P)  // neutral chroma: a grey picture
    for (int p = 1; p < 3; ++p) std::memset(f->data[p], 128, static_cast<std::size_t>(f->linesize[p]) * ((h + 1) / 2));
  return f;
}

// The bytes from the end of the picture to the end of its buffer.
std::ptrdiff_t Slack(const cv::Mat& bgr) { return bgr.datalimit - (bgr.data + bgr.rows * bgr.step[0]); }

TEST(BgrConverter, WritesStayInsideTheBufferAtEverySize) {
  const AVPixelFormat formats[] = {AV_PIX_FMT_YUV420P, AV_PIX_FMT_YUVJ420P, AV_PIX_FMT_NV12,   AV_PIX_FMT_YUV444P,
                                   AV_PIX_FMT_GRAY8,   AV_PIX_FMT_RGB24,    AV_PIX_FMT_YUYV422};
  std::vector<std::pair<int, int>> sizes;
  for (int w = 1; w <= 40; ++w)
    for (int h : {1, 2, 3, 24}) sizes.push_back({w, h});
  sizes.push_back({360, 288});
  sizes.push_back({561, 7});
  sizes.push_back({854, 480});
  sizes.push_back({1366, 4});
  std::ptrdiff_t worst = 0;
  for (const AVPixelFormat format : formats) {
    BgrConverter converter;
    for (const auto& [w, h] : sizes) {
      auto frame = Uniform(format, w, h, 0x82);
      ASSERT_NE(frame, nullptr);
      cv::Mat bgr, gray;
      converter.Convert(*frame, "test", &bgr, &gray);
      ASSERT_EQ(bgr.cols, w);
      ASSERT_EQ(bgr.rows, h);
      ASSERT_GE(Slack(bgr), BgrConverter::kSlackBytes) << w << "x" << h;
      // Again into the same (reused) buffer with a canary after the picture.
      std::uint8_t* end = bgr.data + bgr.rows * bgr.step[0];
      std::memset(end, 0xAB, static_cast<std::size_t>(Slack(bgr)));
      const std::uint8_t* before = bgr.data;
      converter.Convert(*frame, "test", &bgr, &gray);
      ASSERT_EQ(bgr.data, before) << "the buffer is reused while nobody else holds it";
      std::ptrdiff_t written = 0;
      for (std::ptrdiff_t i = Slack(bgr) - 1; i >= 0; --i)
        if (end[i] != 0xAB) {
          written = i + 1;
          break;
        }
      EXPECT_LE(written, BgrConverter::kSlackBytes / 4)
          << av_get_pix_fmt_name(format) << " " << w << "x" << h << ": swscale wrote " << written
          << " bytes past the picture, close to the slack";
      worst = std::max(worst, written);
      // A uniform picture converts to a uniform one (within the scaler's rounding, 2 levels):
      // every pixel written, none left over from the buffer.
      const cv::Vec3b first = bgr.at<cv::Vec3b>(0, 0);
      int wrong = 0;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          for (int c = 0; c < 3; ++c) wrong += std::abs(bgr.at<cv::Vec3b>(y, x)[c] - first[c]) > 2;
      EXPECT_EQ(wrong, 0) << av_get_pix_fmt_name(format) << " " << w << "x" << h;
      if (format == AV_PIX_FMT_YUV420P) {
        // Limited-range Y 130 with neutral chroma is grey (130 - 16) * 255 / 219 = 133.
        EXPECT_NEAR(first[2], 133, 2) << w << "x" << h;
        EXPECT_NEAR(gray.at<std::uint8_t>(h - 1, w - 1), 133, 2) << w << "x" << h;
      }
    }
  }
  RecordProperty("most_bytes_written_past_a_picture", static_cast<int>(worst));
}

TEST(BgrConverter, AFrameTheCallerKeptIsNotOverwritten) {
  BgrConverter converter;
  auto dark = Uniform(AV_PIX_FMT_YUV420P, 8, 8, 16), light = Uniform(AV_PIX_FMT_YUV420P, 8, 8, 235);
  cv::Mat bgr, gray;
  converter.Convert(*dark, "test", &bgr, &gray);
  const cv::Mat kept_bgr = bgr, kept_gray = gray;
  converter.Convert(*light, "test", &bgr, &gray);
  EXPECT_EQ(kept_gray.at<std::uint8_t>(0, 0), 0);
  EXPECT_EQ(gray.at<std::uint8_t>(0, 0), 255);
  EXPECT_NE(kept_bgr.data, bgr.data);
}

TEST(BgrConverter, UnreadablePixelFormatNamesTheStream) {
  BgrConverter converter;
  auto frame = Uniform(AV_PIX_FMT_YUV420P, 4, 4, 0);
  frame->format = AV_PIX_FMT_NONE;
  cv::Mat bgr, gray;
  try {
    converter.Convert(*frame, "clip.mp4", &bgr, &gray);
    FAIL() << "converted a frame without a pixel format";
  } catch (const Error& e) {
    EXPECT_NE(DescribeException(e).find("clip.mp4: cannot convert pixel format"), std::string::npos)
        << DescribeException(e);
  }
}

}  // namespace
}  // namespace vox::video
