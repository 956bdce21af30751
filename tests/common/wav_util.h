// A 16-bit mono WAV of given samples, for the suites that make their audio at test time
// (nothing opaque committed).
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

namespace vox::testutil {

inline std::filesystem::path WriteWav(const std::filesystem::path& path, const std::vector<int16_t>& s,
                                      int rate = 16000) {
  const auto n = static_cast<uint32_t>(s.size());
  std::ofstream f(path, std::ios::binary);
  auto u32 = [&](uint32_t v) { f.write(reinterpret_cast<const char*>(&v), 4); };
  auto u16 = [&](uint16_t v) { f.write(reinterpret_cast<const char*>(&v), 2); };
  f.write("RIFF", 4), u32(36 + 2 * n), f.write("WAVEfmt ", 8), u32(16), u16(1), u16(1);
  u32(static_cast<uint32_t>(rate)), u32(static_cast<uint32_t>(2 * rate)), u16(2), u16(16);
  f.write("data", 4), u32(2 * n);
  f.write(reinterpret_cast<const char*>(s.data()), static_cast<std::streamsize>(2 * n));
  return path;
}

}  // namespace vox::testutil
