// What every fuzz target shares: the verdict on one input. A vox::Error is the parser's correct
// answer to bad input; any other exception escaping is a bug, reported like a crash so that
// libFuzzer keeps the input (fuzz/README.md). So is a vox::Error that carries another exception
// nested in it: WithContext wraps whatever it catches, so an internal error (VOX_ASSERT's
// std::logic_error, a std::out_of_range) would otherwise pass for a clean refusal.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <typeinfo>

#include "core/error.h"
#include "core/log.h"

namespace vox::fuzz {

// The input as text, for the parsers that take a string.
inline std::string_view AsText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// The type of the first exception in the nested chain of `e` that is not a vox::Error, or "".
inline std::string ForeignCause(const std::exception& e) {
  if (dynamic_cast<const Error*>(&e) == nullptr) return typeid(e).name();
  const auto* nested = dynamic_cast<const std::nested_exception*>(&e);
  if (nested == nullptr || !nested->nested_ptr()) return "";
  try {
    nested->rethrow_nested();
  } catch (const std::exception& inner) {
    return ForeignCause(inner);
  } catch (...) {
    return "a non-std exception";
  }
  return "";
}

// Runs `body` on one input. Errors that name the problem are expected; anything else aborts.
// The library's progress messages are silenced once: they would only slow the fuzzer down.
template <typename Body>
int Run(Body&& body) {
  static const bool quiet = [] {
    SetVerbosity(Verbosity::kQuiet);
    return true;
  }();
  (void)quiet;
  try {
    body();
  } catch (const Error& e) {
    if (const std::string cause = ForeignCause(e); !cause.empty()) {
      std::fprintf(stderr, "fuzz: %s inside a vox::Error: %s\n", cause.c_str(),
                   DescribeException(e).c_str());
      std::abort();
    }
    // The one-line message must exist: an empty one would leave the user with nothing.
    if (DescribeException(e).empty()) {
      std::fprintf(stderr, "fuzz: vox::Error with an empty message\n");
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: %s escaped: %s\n", typeid(e).name(), DescribeException(e).c_str());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz: a non-std exception escaped\n");
    std::abort();
  }
  return 0;
}

}  // namespace vox::fuzz
