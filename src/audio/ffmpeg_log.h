// FFmpeg's own log lines ("[aac @ 0x...] Input buffer exhausted") through voxface's log sink
// (core/log.h) instead of straight to stderr, so an application that set a log callback gets
// them too and a quiet run stays quiet. Process-wide, as FFmpeg's logger is.
#pragma once

namespace vox::audio {

// Installs the forwarding once (thread-safe; later calls do nothing). FFmpeg's level still
// filters first (the decoders set it); what passes goes to EmitLog at debug level for warnings
// and info level for errors.
void RouteFfmpegLog();

}  // namespace vox::audio
