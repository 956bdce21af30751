#include "core/log.h"

#include <atomic>

namespace vox {
namespace {
std::atomic<Verbosity> g_verbosity{Verbosity::kInfo};
}  // namespace

Verbosity GetVerbosity() { return g_verbosity.load(); }
void SetVerbosity(Verbosity v) { g_verbosity.store(v); }

}  // namespace vox
