// The voxface model file container: a versioned, checksummed sequence of named, typed sections
// (the byte layout and version policy are in docs/model-format.md). Trained face spaces, HMMs and
// the reference face image of the animate pipeline all travel in one such file.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <boost/crc.hpp>

namespace vox::model {

// 8 bytes, NUL-terminated so that `head -c 8` shows the name and no text format starts this way.
inline constexpr std::string_view kMagic{"VOXFACE\0", 8};
// Bumped whenever the byte layout changes; readers accept exactly the versions they know.
inline constexpr std::uint32_t kFormatVersion = 1;
// magic (8) + version (4) + section count (4) + file size (8).
inline constexpr std::size_t kHeaderBytes = 24;
// The CRC-32 trailer.
inline constexpr std::size_t kTrailerBytes = 4;
// Smallest possible section: name length (4) + 1-byte name + type (1) + payload length (8).
inline constexpr std::size_t kMinSectionBytes = 14;
// Section names are short identifiers ("face.pca.basis"); a longer one is a corrupt header.
inline constexpr std::size_t kMaxNameBytes = 1024;
// The largest row or column count of an f64 matrix section: INT32_MAX, since states, points and
// dimensions are ints everywhere they are used (the payload's size bounds rows x cols anyway).
inline constexpr std::uint64_t kMaxMatrixSide = 2147483647;

// The type tag stored with each section (one byte on disk; the values are part of the format).
enum class SectionType : std::uint8_t {
  kMatrixF64 = 1,  // u64 rows, u64 cols, rows*cols f64 in row-major order
  kVectorI64 = 2,  // n i64 (n = payload bytes / 8)
  kString = 3,     // UTF-8 text
  kJson = 4,       // UTF-8 JSON text (nlohmann::json::dump())
  kBytes = 5,      // opaque bytes, e.g. an encoded PNG
};

// Human-readable type name for error messages ("an f64 matrix", "JSON text", ...).
inline std::string_view SectionTypeName(SectionType type) {
  switch (type) {
    case SectionType::kMatrixF64: return "an f64 matrix";
    case SectionType::kVectorI64: return "an i64 vector";
    case SectionType::kString: return "a UTF-8 string";
    case SectionType::kJson: return "JSON text";
    case SectionType::kBytes: return "raw bytes";
  }
  return "an unknown type";
}

// True when `tag` is one of the SectionType values above (an unknown tag means a newer or
// corrupt file, never a section to skip).
inline bool IsKnownSectionType(std::uint8_t tag) {
  return tag >= static_cast<std::uint8_t>(SectionType::kMatrixF64) &&
         tag <= static_cast<std::uint8_t>(SectionType::kBytes);
}

// CRC-32 (IEEE 802.3, boost::crc_32_type) of `bytes`: catches any single flipped byte and every
// burst up to 32 bits, which is what a damaged download or disk looks like.
inline std::uint32_t Crc32(std::string_view bytes) {
  boost::crc_32_type crc;
  crc.process_bytes(bytes.data(), bytes.size());
  return crc.checksum();
}

}  // namespace vox::model
