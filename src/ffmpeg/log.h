// FFmpeg's own log lines ("[aac @ 0x...] Input buffer exhausted") through voxface's log sink
// (core/log.h) instead of straight to stderr, so an application that set a log callback gets
// them too and a quiet run stays quiet. Process-wide, as FFmpeg's logger is.
#pragma once

extern "C" {
#include <libavutil/log.h>
}

#include "core/log.h"

namespace vox::ffmpeg {

// Installs the forwarding once (thread-safe; later calls do nothing). FFmpeg's level still
// filters first (the decoders set it); what passes goes to EmitLog at debug level for warnings
// and info level for errors.
void RouteFfmpegLog();

// FFmpeg logs every damaged packet to stderr; our own errors and LogInfo already say what went
// wrong and name the file, so its chatter is shown only at --verbose (debug) level.
inline void SetFfmpegLogLevel() {
  av_log_set_level(GetVerbosity() >= Verbosity::kDebug ? AV_LOG_WARNING : AV_LOG_FATAL);
}

}  // namespace vox::ffmpeg
