#include "core/log.h"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace vox {
namespace {
std::atomic<Verbosity> g_verbosity{Verbosity::kInfo};
std::mutex g_sink_mutex;
LogSink& Sink() {
  static LogSink sink;
  return sink;
}
}  // namespace

Verbosity GetVerbosity() { return g_verbosity.load(); }
void SetVerbosity(Verbosity v) { g_verbosity.store(v); }

void SetLogSink(LogSink sink) {
  const std::lock_guard lock(g_sink_mutex);
  Sink() = std::move(sink);
}

void EmitLog(Verbosity level, const std::string& message) {
  const std::lock_guard lock(g_sink_mutex);
  if (Sink()) {
    Sink()(level, message);
  } else {
    fmt::print(stderr, "{}\n", message);
  }
}

}  // namespace vox
