// Progress and diagnostics. By default they go to stderr so that stdout stays clean for data
// (--quiet silences them); a library user redirects them with SetLogSink (the public API's
// SetLogCallback), so an embedding application owns its own output.
#pragma once

#include <functional>
#include <string>

#include <fmt/format.h>

// The log's state (level and sink) must be one per process, yet both shared libraries hold a
// copy of this stage (libvoxface exports only the public API, so libvoxface_train carries its
// own objects): these four keep default visibility, so the dynamic linker binds every caller to
// the first copy loaded and SetLogCallback / SetLogLevel reach the training library's messages.
#ifndef VOX_PROCESS_WIDE
#define VOX_PROCESS_WIDE __attribute__((visibility("default")))
#endif

namespace vox {

enum class Verbosity { kQuiet = 0, kInfo = 1, kDebug = 2 };

VOX_PROCESS_WIDE Verbosity GetVerbosity();
VOX_PROCESS_WIDE void SetVerbosity(Verbosity v);

// Receives every message at or below the verbosity, one line without its newline. Empty: the
// default, stderr. Called under a lock, so messages from worker threads never interleave.
using LogSink = std::function<void(Verbosity level, const std::string& message)>;
VOX_PROCESS_WIDE void SetLogSink(LogSink sink);
VOX_PROCESS_WIDE void EmitLog(Verbosity level, const std::string& message);

template <typename... Args>
void LogInfo(fmt::format_string<Args...> format, Args&&... args) {
  if (GetVerbosity() >= Verbosity::kInfo)
    EmitLog(Verbosity::kInfo, fmt::format(format, std::forward<Args>(args)...));
}

template <typename... Args>
void LogDebug(fmt::format_string<Args...> format, Args&&... args) {
  if (GetVerbosity() >= Verbosity::kDebug)
    EmitLog(Verbosity::kDebug, fmt::format(format, std::forward<Args>(args)...));
}

}  // namespace vox
