#include "core/temporaries.h"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>

namespace vox {
namespace {

enum State : int { kFree = 0, kClaimed = 1, kLive = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  char path[kMaxTemporaryPath];
};
std::array<Slot, kMaxTemporaries> slots;

extern "C" void OnSignal(int sig) {
  RemoveLiveTemporaries();
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

}  // namespace

void RegisterTemporary(const std::string& path) {
  if (path.size() + 1 > static_cast<std::size_t>(kMaxTemporaryPath)) return;
  for (Slot& s : slots) {
    int expected = kFree;
    if (!s.state.compare_exchange_strong(expected, kClaimed)) continue;
    std::memcpy(s.path, path.c_str(), path.size() + 1);
    s.state.store(kLive, std::memory_order_release);
    return;
  }
}

void UnregisterTemporary(const std::string& path) {
  for (Slot& s : slots)
    if (s.state.load(std::memory_order_acquire) == kLive && path == s.path) {
      s.state.store(kFree, std::memory_order_release);
      return;
    }
}

void RemoveLiveTemporaries() {
  for (Slot& s : slots)
    if (s.state.load(std::memory_order_acquire) == kLive) ::unlink(s.path);
}

void InstallTemporaryCleanup() {
  static std::atomic<bool> installed{false};
  if (installed.exchange(true)) return;
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &action, nullptr);
}

}  // namespace vox
