// Little-endian encoding helpers for the model file container (docs/model-format.md). The file is
// little-endian on every host, so a model written on one machine loads bit-exactly on another.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>

namespace vox::model {

// Appends the little-endian bytes of an unsigned integer.
template <typename U>
void AppendLe(std::string& out, U value) {
  static_assert(std::is_unsigned_v<U>);
  for (std::size_t i = 0; i < sizeof(U); ++i)
    out.push_back(static_cast<char>(static_cast<std::uint8_t>(value >> (8 * i))));
}

// Appends a double as its IEEE-754 bit pattern (little-endian), so denormals and signed zeros
// survive unchanged.
inline void AppendDouble(std::string& out, double value) {
  AppendLe(out, std::bit_cast<std::uint64_t>(value));
}

// Reads an unsigned little-endian integer at `offset`; the caller has checked the bounds.
template <typename U>
U ReadLe(std::string_view bytes, std::size_t offset) {
  static_assert(std::is_unsigned_v<U>);
  U value = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i)
    value |= static_cast<U>(static_cast<std::uint8_t>(bytes[offset + i])) << (8 * i);
  return value;
}

inline double ReadDouble(std::string_view bytes, std::size_t offset) {
  return std::bit_cast<double>(ReadLe<std::uint64_t>(bytes, offset));
}

// True when `text` is well-formed UTF-8 (no overlongs, no surrogates, nothing above U+10FFFF):
// names and string sections are promised to be UTF-8 by the format.
inline bool IsValidUtf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<std::uint8_t>(text[i]);
    std::size_t n = 0;
    std::uint32_t cp = 0, min = 0;
    if (c < 0x80) { ++i; continue; }
    if ((c & 0xE0) == 0xC0) { n = 1; cp = c & 0x1F; min = 0x80; }
    else if ((c & 0xF0) == 0xE0) { n = 2; cp = c & 0x0F; min = 0x800; }
    else if ((c & 0xF8) == 0xF0) { n = 3; cp = c & 0x07; min = 0x10000; }
    else return false;
    if (i + n >= text.size()) return false;  // truncated sequence
    for (std::size_t k = 1; k <= n; ++k) {
      const auto cc = static_cast<std::uint8_t>(text[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (cc & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += n + 1;
  }
  return true;
}

}  // namespace vox::model
