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

// Throws vox::Error with a formatted message.
template <typename... Args>
[[noreturn]] void Fail(fmt::format_string<Args...> format, Args&&... args) {
  throw Error(fmt::format(format, std::forward<Args>(args)...));
}

// Runs body(); if it throws, rethrows nested inside an Error carrying `context`
// (e.g. "reading clip.mpg"), so the final message reads "context: cause".
template <typename Body>
auto WithContext(const std::string& context, Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (...) {
    std::throw_with_nested(Error(context));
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
