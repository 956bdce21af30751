// The FFmpeg video reader (src/video/video_reader.*) from memory through its custom AVIOContext:
// probe, stream selection, decoding, conversion to BGR and gray, and the frame times. Every
// frame must have the size the reader reports and strictly increasing, finite times. Frames are
// limited to a megapixel (VideoReaderOptions::max_pixels) rather than the default 67: a legal
// 8192 x 8192 picture takes seconds to convert under ASan, which is the sanitizer's cost, not a
// bug, and would drown the real timeouts.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "ffmpeg_alloc_cap.h"
#include "fuzz_util.h"
#include "video/video_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vox::fuzz::CapFfmpegAllocations();
  auto bytes = std::make_shared<const std::string>(vox::fuzz::AsText(data, size));
  return vox::fuzz::Run([&] {
    vox::video::VideoReaderOptions options;
    options.max_pixels = 1 << 20;
    auto reader = vox::video::OpenVideoBytes(bytes, "fuzz.video", options);
    vox::video::VideoFrame frame;
    double last = -1;
    while (reader->Next(&frame)) {
      const bool sane = frame.bgr.cols * frame.bgr.rows <= options.max_pixels &&
                        frame.bgr.type() == CV_8UC3 && frame.gray.type() == CV_8UC1 &&
                        frame.bgr.size() == frame.gray.size() && !frame.bgr.empty() &&
                        std::isfinite(frame.time_s) && frame.time_s > last;
      if (!sane) {
        std::fprintf(stderr, "fuzz: frame %lld is malformed or out of time order: bgr %dx%d type %d, "
                     "gray %dx%d type %d, time %g after %g\n", static_cast<long long>(frame.index),
                     frame.bgr.cols, frame.bgr.rows, frame.bgr.type(), frame.gray.cols, frame.gray.rows,
                     frame.gray.type(), frame.time_s, last);
        std::abort();
      }
      last = frame.time_s;
    }
  });
}
