#include "ffmpeg/handles.h"

namespace vox::ffmpeg {

std::string AvErrorText(int code) {
  char buffer[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buffer, sizeof(buffer));
  return buffer;
}

}  // namespace vox::ffmpeg
