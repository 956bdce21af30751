// Progress and diagnostics. By default they go to stderr so that stdout stays clean for data
// (--quiet silences them); a library user redirects them with SetLogSink (the public API's
// SetLogCallback), so an embedding application owns its own output.
#pragma once

#include <functional>
#include <string>

#include <fmt/format.h>

// The log's state (level and sink) is one per process: this stage lives in libvoxface alone, and
// libvoxface_train calls it there (src/api/internal.h), so SetLogCallback / SetLogLevel reach
// the training library's messages too.

namespace vox {

enum class Verbosity { kQuiet = 0, kInfo = 1, kDebug = 2 };

Verbosity GetVerbosity();
void SetVerbosity(Verbosity v);

// Receives every message at or below the verbosity, one line without its newline. Empty: the
// default, stderr. Called under a lock, so messages from worker threads never interleave.
using LogSink = std::function<void(Verbosity level, const std::string& message)>;
void SetLogSink(LogSink sink);
void EmitLog(Verbosity level, const std::string& message);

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
