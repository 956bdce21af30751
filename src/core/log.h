// Progress and diagnostics go to stderr so that stdout stays clean for data; --quiet silences them.
#pragma once

#include <cstdio>

#include <fmt/format.h>

namespace vox {

enum class Verbosity { kQuiet = 0, kInfo = 1, kDebug = 2 };

Verbosity GetVerbosity();
void SetVerbosity(Verbosity v);

template <typename... Args>
void LogInfo(fmt::format_string<Args...> format, Args&&... args) {
  if (GetVerbosity() >= Verbosity::kInfo)
    fmt::print(stderr, "{}\n", fmt::format(format, std::forward<Args>(args)...));
}

template <typename... Args>
void LogDebug(fmt::format_string<Args...> format, Args&&... args) {
  if (GetVerbosity() >= Verbosity::kDebug)
    fmt::print(stderr, "{}\n", fmt::format(format, std::forward<Args>(args)...));
}

}  // namespace vox
