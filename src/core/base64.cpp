// RFC 4648 §4 base64, for the photo and the audio inside the player page and the buffer of a
// .gltf file. Streamed in chunks so a long
// recording is never held twice as text.
#include <algorithm>
#include <array>
#include <sstream>

#include "core/base64.h"

namespace vox {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// Encodes 1-3 bytes into 4 characters, padding with '=' for a short final group.
void EncodeGroup(const std::uint8_t* in, std::size_t n, char* out) {
  const std::uint32_t v = (std::uint32_t{in[0]} << 16) | (n > 1 ? std::uint32_t{in[1]} << 8 : 0u) |
                          (n > 2 ? std::uint32_t{in[2]} : 0u);
  out[0] = kAlphabet[(v >> 18) & 63];
  out[1] = kAlphabet[(v >> 12) & 63];
  out[2] = n > 1 ? kAlphabet[(v >> 6) & 63] : '=';
  out[3] = n > 2 ? kAlphabet[v & 63] : '=';
}

}  // namespace

void WriteBase64(std::span<const std::uint8_t> bytes, std::ostream& out) {
  // 3 KiB of input per write: a multiple of 3, so only the very last group can be short.
  constexpr std::size_t kChunk = 3 * 1024;
  std::array<char, kChunk / 3 * 4> buf;
  for (std::size_t pos = 0; pos < bytes.size(); pos += kChunk) {
    const std::size_t len = std::min(kChunk, bytes.size() - pos);
    std::size_t o = 0;
    for (std::size_t i = 0; i < len; i += 3, o += 4)
      EncodeGroup(bytes.data() + pos + i, std::min<std::size_t>(3, len - i), buf.data() + o);
    out.write(buf.data(), static_cast<std::streamsize>(o));
  }
}

std::string Base64Encode(std::span<const std::uint8_t> bytes) {
  std::ostringstream out;
  WriteBase64(bytes, out);
  return std::move(out).str();
}

}  // namespace vox
