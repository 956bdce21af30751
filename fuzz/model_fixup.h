// A mutated model file almost never carries the right length field and CRC-32, so the reader
// would refuse it before looking at a single section. The model targets therefore also parse a
// copy with both fields recomputed, which lets the fuzzer reach every section's checks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "model/model_file.h"

namespace vox::fuzz {

// `bytes` with the header's file size and the CRC-32 trailer made consistent, or nullopt when it
// does not start with the magic or is shorter than a header and trailer (nothing to repair).
inline std::optional<std::string> RepairedModel(std::string bytes) {
  using namespace vox::model;
  if (bytes.size() < kHeaderBytes + kTrailerBytes || bytes.compare(0, kMagic.size(), kMagic) != 0)
    return std::nullopt;
  const std::uint64_t n = bytes.size();
  for (int i = 0; i < 8; ++i) bytes[16 + i] = static_cast<char>(n >> (8 * i));
  const std::size_t body = bytes.size() - kTrailerBytes;
  const std::uint32_t crc = Crc32(std::string_view(bytes).substr(0, body));
  for (int i = 0; i < 4; ++i) bytes[body + i] = static_cast<char>(crc >> (8 * i));
  return bytes;
}

}  // namespace vox::fuzz
