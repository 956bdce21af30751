#include "video/frame_grab.h"

#include "core/error.h"
#include "video/png.h"
#include "video/video_reader.h"

namespace vox::video {

std::vector<uint8_t> EncodeFramePng(const std::string& path, int frame) {
  return WithContext("reference frame of " + path, [&] {
    auto reader = OpenVideo(path);
    VideoFrame f;
    for (int t = 0; t <= frame; ++t)
      if (!reader->Next(&f)) Fail("video has no frame {}", frame);
    return EncodePng(f.bgr);
  });
}

}  // namespace vox::video
