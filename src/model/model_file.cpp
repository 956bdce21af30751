#include "model/model_file.h"

#include <boost/crc.hpp>

namespace vox::model {

std::string_view SectionTypeName(SectionType type) {
  switch (type) {
    case SectionType::kMatrixF64: return "an f64 matrix";
    case SectionType::kVectorI64: return "an i64 vector";
    case SectionType::kString: return "a UTF-8 string";
    case SectionType::kJson: return "JSON text";
    case SectionType::kBytes: return "raw bytes";
  }
  return "an unknown type";
}

bool IsKnownSectionType(std::uint8_t tag) {
  return tag >= static_cast<std::uint8_t>(SectionType::kMatrixF64) &&
         tag <= static_cast<std::uint8_t>(SectionType::kBytes);
}

std::uint32_t Crc32(std::string_view bytes) {
  boost::crc_32_type crc;
  crc.process_bytes(bytes.data(), bytes.size());
  return crc.checksum();
}

}  // namespace vox::model
