// Temporary files being written (AtomicFile's "<path>.tmp-<pid>"), so that an interrupted run
// leaves none behind: on SIGINT, SIGTERM or SIGHUP the handler InstallTemporaryCleanup sets up
// unlinks every live one and then dies of the signal as it would have (exit status 128 + n).
// The registry is a fixed table of slots claimed with atomics, so the handler reads it without
// locks or allocation (async-signal-safe: only unlink, signal and raise).
#pragma once

#include <string>

// One registry per process although both shared libraries carry this stage (see core/log.h):
// default visibility binds every caller to one copy.
#ifndef VOX_PROCESS_WIDE
#define VOX_PROCESS_WIDE __attribute__((visibility("default")))
#endif

namespace vox {

// At most kMaxTemporaries at once (a run writes a few); beyond that a path is simply not
// tracked. Paths longer than kMaxTemporaryPath bytes are not tracked either.
inline constexpr int kMaxTemporaries = 64;
inline constexpr int kMaxTemporaryPath = 4096;

VOX_PROCESS_WIDE void RegisterTemporary(const std::string& path);
VOX_PROCESS_WIDE void UnregisterTemporary(const std::string& path);
// Installs the handler for SIGINT, SIGTERM and SIGHUP (idempotent). Applications that handle
// those signals themselves should call RemoveLiveTemporaries from their own handler instead.
VOX_PROCESS_WIDE void InstallTemporaryCleanup();
// Unlinks every registered temporary (async-signal-safe).
VOX_PROCESS_WIDE void RemoveLiveTemporaries();

}  // namespace vox
