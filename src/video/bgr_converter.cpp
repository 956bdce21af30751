#include "video/bgr_converter.h"

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace vox::video {
namespace {

// swscale wants the range as a flag, not as the deprecated full-range "J" pixel formats.
AVPixelFormat WithoutJpegRange(AVPixelFormat f, bool* full_range) {
  switch (f) {
    case AV_PIX_FMT_YUVJ420P: *full_range = true; return AV_PIX_FMT_YUV420P;
    case AV_PIX_FMT_YUVJ422P: *full_range = true; return AV_PIX_FMT_YUV422P;
    case AV_PIX_FMT_YUVJ444P: *full_range = true; return AV_PIX_FMT_YUV444P;
    case AV_PIX_FMT_YUVJ440P: *full_range = true; return AV_PIX_FMT_YUV440P;
    default: return f;
  }
}

// swscale's special unscaled yuv-to-rgb SIMD converters (FFmpeg 5.1, used for yuv420p / yuv422p
// of even height) leave the last w % 16 columns unwritten when that remainder is 1-7 on a
// picture wider than 16: an 854x480 frame had 6 garbage columns, 1366 wide would too. Accurate
// rounding keeps swscale on its general path, right at every width but 4x slower (0.44 instead of
// 0.11 ms a 640x480 frame), and with pixels a level or two apart from the fast path's; so the fast
// path stays where it is right (GRID's 360, 640, 1280, 1920), and the tracker sees the same
// pixels there as before. tests/video/bgr_converter_test.cpp checks every width to 40 and 854.
bool FastPathWritesEveryColumn(int w) { return w <= 16 || w % 16 == 0 || w % 16 >= 8; }

bool Unshared(const cv::Mat& m) { return m.u != nullptr && m.u->refcount == 1; }

void PrepareGray(cv::Mat* m, int rows, int cols) {
  const bool reusable = Unshared(*m) && !m->isSubmatrix() && m->rows == rows && m->cols == cols &&
                        m->type() == CV_8UC1;
  if (!reusable) *m = cv::Mat(rows, cols, CV_8UC1);
}

// The picture is a view of the first `rows` rows of a buffer with whole spare rows after it,
// at least kSlackBytes of them.
void PrepareBgr(cv::Mat* m, int rows, int cols) {
  const std::ptrdiff_t row_bytes = static_cast<std::ptrdiff_t>(cols) * 3;
  const int spare_rows = static_cast<int>((BgrConverter::kSlackBytes + row_bytes - 1) / row_bytes);
  const std::ptrdiff_t needed = (static_cast<std::ptrdiff_t>(rows) + spare_rows) * row_bytes;
  const bool reusable = Unshared(*m) && m->rows == rows && m->cols == cols && m->type() == CV_8UC3 &&
                        m->data == m->datastart && m->step[0] == static_cast<size_t>(row_bytes) &&
                        m->datalimit - m->datastart >= needed;
  if (!reusable) *m = cv::Mat(rows + spare_rows, cols, CV_8UC3).rowRange(0, rows);
}

}  // namespace

void BgrConverter::Convert(const AVFrame& frame, const std::string& name, cv::Mat* bgr, cv::Mat* gray) {
  const int w = frame.width, h = frame.height;
  bool full_range = frame.color_range == AVCOL_RANGE_JPEG;
  const AVPixelFormat src = WithoutJpegRange(static_cast<AVPixelFormat>(frame.format), &full_range);
  if (!sws_isSupportedInput(src)) {
    const char* format = av_get_pix_fmt_name(src);  // null for a format FFmpeg does not know
    Fail("{}: cannot convert pixel format {} to BGR", name, format ? format : "(unknown)");
  }
  const int accuracy = FastPathWritesEveryColumn(w) ? 0 : SWS_ACCURATE_RND;
  sws_.reset(sws_getCachedContext(sws_.release(), w, h, src, w, h, AV_PIX_FMT_BGR24,
                                  SWS_BILINEAR | accuracy, nullptr, nullptr, nullptr));
  if (!sws_) Fail("{}: cannot convert pixel format {} to BGR", name, av_get_pix_fmt_name(src));
  // Honour the stream's matrix (BT.709 for HD, BT.601 otherwise) and range, as vf_scale does.
  sws_setColorspaceDetails(sws_.get(), sws_getCoefficients(frame.colorspace), full_range ? 1 : 0,
                           sws_getCoefficients(SWS_CS_DEFAULT), 1, 0, 1 << 16, 1 << 16);
  PrepareBgr(bgr, h, w);
  uint8_t* dst[4] = {bgr->data, nullptr, nullptr, nullptr};
  int dst_stride[4] = {static_cast<int>(bgr->step[0]), 0, 0, 0};
  sws_scale(sws_.get(), frame.data, frame.linesize, 0, h, dst, dst_stride);
  PrepareGray(gray, h, w);
  cv::cvtColor(*bgr, *gray, cv::COLOR_BGR2GRAY);
}

}  // namespace vox::video
