#include "ffmpeg/log.h"

#include <cstdarg>
#include <mutex>
#include <string>

extern "C" {
#include <libavutil/log.h>
}

#include "core/log.h"

namespace vox::ffmpeg {
namespace {

void Forward(void* avcl, int level, const char* format, va_list args) {
  if (level > av_log_get_level()) return;
  // FFmpeg may send one line in pieces (a prefix, then the text): gather until the newline.
  thread_local std::string pending;
  thread_local int print_prefix = 1;
  char piece[1024];
  av_log_format_line2(avcl, level, format, args, piece, sizeof(piece), &print_prefix);
  pending += piece;
  if (pending.empty() || pending.back() != '\n') return;
  pending.pop_back();
  const Verbosity v = level <= AV_LOG_ERROR ? Verbosity::kInfo : Verbosity::kDebug;
  if (GetVerbosity() >= v) EmitLog(v, pending);
  pending.clear();
}

}  // namespace

void RouteFfmpegLog() {
  static std::once_flag once;
  std::call_once(once, [] { av_log_set_callback(Forward); });
}

}  // namespace vox::ffmpeg
