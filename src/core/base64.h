// RFC 4648 base64 (standard alphabet, '=' padding): the player page's embedded photo and audio,
// a .gltf file's embedded buffer.
#pragma once

#include <cstdint>
#include <ostream>
#include <span>
#include <string>

namespace vox {

std::string Base64Encode(std::span<const std::uint8_t> bytes);
// Streamed in chunks, so a long recording is never held twice as text.
void WriteBase64(std::span<const std::uint8_t> bytes, std::ostream& out);

}  // namespace vox
