// Temporary files being written (AtomicFile's "<path>.tmp-<pid>"), so that an interrupted run
// leaves none behind: on SIGINT, SIGTERM or SIGHUP the handler InstallTemporaryCleanup sets up
// unlinks every live one and then dies of the signal as it would have (exit status 128 + n).
// The registry is a fixed table of slots claimed with atomics, so the handler reads it without
// locks or allocation (async-signal-safe: only unlink, signal and raise).
#pragma once

#include <string>

// One registry per process: like the log (core/log.h), it lives in libvoxface alone.

namespace vox {

// At most kMaxTemporaries at once (a run writes a few); beyond that a path is simply not
// tracked. Paths longer than kMaxTemporaryPath bytes are not tracked either.
inline constexpr int kMaxTemporaries = 64;
inline constexpr int kMaxTemporaryPath = 4096;

void RegisterTemporary(const std::string& path);
void UnregisterTemporary(const std::string& path);
// Installs the handler for SIGINT, SIGTERM and SIGHUP (idempotent). Applications that handle
// those signals themselves should call RemoveLiveTemporaries from their own handler instead.
void InstallTemporaryCleanup();
// Unlinks every registered temporary (async-signal-safe).
void RemoveLiveTemporaries();

}  // namespace vox
