// Version, errors and logging of the public API.
#include "api/internal.h"
#include "core/log.h"
#include "core/temporaries.h"

namespace voxface {

std::string Version() { return VOX_VERSION; }

Error::Error(const std::string& what) : std::runtime_error(what) {}
UsageError::UsageError(const std::string& what) : Error(what) {}

void SetLogCallback(LogCallback callback) {
  if (!callback) {
    vox::SetLogSink({});
    return;
  }
  vox::SetLogSink([callback = std::move(callback)](vox::Verbosity level, const std::string& message) {
    callback(static_cast<LogLevel>(level), message);
  });
}

void RemoveTemporariesOnSignals() { vox::InstallTemporaryCleanup(); }

void SetLogLevel(LogLevel level) { vox::SetVerbosity(static_cast<vox::Verbosity>(level)); }

LogLevel GetLogLevel() { return static_cast<LogLevel>(vox::GetVerbosity()); }

void Log(LogLevel level, const std::string& message) {
  if (level == LogLevel::kQuiet || level > GetLogLevel()) return;
  vox::EmitLog(static_cast<vox::Verbosity>(level), message);
}

}  // namespace voxface
