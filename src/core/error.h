// One project exception type for user and input errors, with context chained by nesting
// (std::throw_with_nested, as Rhubarb Lip Sync does) and unwound into one line in main().
#pragma once

#include <exception>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace vox {

// A user-facing error: bad input, a missing file, an impossible option. The message names the
// file (or option) and the problem in one line; never a stack trace.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
  Error(const Error&) = default;
  Error& operator=(const Error&) = default;
  // Out of line (error.cpp), so its one definition is libvoxface's, for libvoxface_train too.
  ~Error() override;
};

// An option the caller set out of range, or options that contradict each other: the caller's
// mistake, known before any input is read. The CLI reports it as a usage error (exit 2), the
// public API as voxface::UsageError; every other Error is the work's failure (exit 1).
class OptionError : public Error {
 public:
  explicit OptionError(const std::string& what) : Error(what) {}
  ~OptionError() override;
};

// Throws vox::Error with a formatted message.
template <typename... Args>
[[noreturn]] void Fail(fmt::format_string<Args...> format, Args&&... args) {
  throw Error(fmt::format(format, std::forward<Args>(args)...));
}

// Throws vox::OptionError with a formatted message; name the flag or key and the allowed range.
template <typename... Args>
[[noreturn]] void FailOption(fmt::format_string<Args...> format, Args&&... args) {
  throw OptionError(fmt::format(format, std::forward<Args>(args)...));
}

// Runs body(); if it throws, rethrows nested inside an Error carrying `context`
// (e.g. "reading clip.mpg"), so the final message reads "context: cause". An OptionError stays
// one: the context does not turn the caller's mistake into the work's failure.
template <typename Body>
auto WithContext(const std::string& context, Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const OptionError&) {
    std::throw_with_nested(OptionError(context));
  } catch (...) {
    std::throw_with_nested(Error(context));
  }
}

// Runs body(), a check of the caller's options; a vox::Error it throws (a recipe that does not
// parse) is the caller's mistake, so it leaves as an OptionError carrying `context`.
template <typename Body>
void AsOptionError(const std::string& context, Body&& body) {
  try {
    body();
  } catch (const Error&) {
    std::throw_with_nested(OptionError(context));
  }
}

// Flattens a chain of nested exceptions into "outer: inner: innermost".
std::string DescribeException(const std::exception& e);

}  // namespace vox

// Internal invariant: stays on in every build type, because a silent NaN is worse than a stop.
#define VOX_ASSERT(cond)                                                                  \
  do {                                                                                    \
    if (!(cond)) throw std::logic_error(fmt::format("internal error: {} ({}:{})", #cond,  \
                                                    __FILE__, __LINE__));                 \
  } while (0)
