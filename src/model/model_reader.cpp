#include "model/model_reader.h"

#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "model/byte_io.h"

namespace vox::model {
namespace {

// Checks one section's payload against its type, so that getters never meet a malformed value.
void CheckPayload(std::string_view payload, SectionType type, const std::string& where) {
  switch (type) {
    case SectionType::kMatrixF64: {
      if (payload.size() < 16) Fail("{}: matrix payload shorter than its shape", where);
      const auto rows = ReadLe<std::uint64_t>(payload, 0);
      const auto cols = ReadLe<std::uint64_t>(payload, 8);
      const std::uint64_t cells = (payload.size() - 16) / 8;
      // Compare by division so absurd shapes cannot overflow rows * cols.
      const bool fits = (rows == 0 || cols == 0) ? payload.size() == 16
                        : cols <= cells / rows && rows * cols * 8 == payload.size() - 16;
      if (!fits)
        Fail("{}: matrix shape {} x {} does not match its {} payload bytes", where, rows, cols,
             payload.size());
      // A side may be large only when the other is 0 (an empty matrix takes no payload), so
      // both are bounded: every user indexes states, points and dimensions with an int.
      if (rows > kMaxMatrixSide || cols > kMaxMatrixSide)
        Fail("{}: matrix shape {} x {} too large (at most {} a side)", where, rows, cols, kMaxMatrixSide);
      for (std::size_t k = 16; k < payload.size(); k += 8)
        if (!std::isfinite(ReadDouble(payload, k)))
          Fail("{}: matrix holds NaN or Inf at cell {}", where, (k - 16) / 8);
      return;
    }
    case SectionType::kVectorI64:
      if (payload.size() % 8 != 0) Fail("{}: i64 payload of {} bytes", where, payload.size());
      return;
    case SectionType::kString:
      if (!IsValidUtf8(payload)) Fail("{}: string is not valid UTF-8", where);
      return;
    case SectionType::kJson:
      if (!IsValidUtf8(payload) || !nlohmann::json::accept(payload))
        Fail("{}: JSON text does not parse", where);
      return;
    case SectionType::kBytes:
      return;
  }
}

}  // namespace

ModelReader ModelReader::Load(const std::filesystem::path& path) {
  return Parse(ReadFile(path), path.string());
}

ModelReader ModelReader::Parse(std::string bytes, const std::string& source) {
  ModelReader r;
  r.source_ = source;
  r.bytes_ = std::move(bytes);
  const std::string_view b = r.bytes_;
  const std::size_t n = b.size();
  if (n == 0) Fail("{}: empty file, not a voxface model", source);
  if (b.substr(0, kMagic.size()) != kMagic.substr(0, std::min(n, kMagic.size())))
    Fail("{}: not a voxface model (wrong magic bytes)", source);
  if (n < kHeaderBytes + kTrailerBytes)
    Fail("{}: truncated: {} bytes, shorter than the model header", source, n);
  r.version_ = ReadLe<std::uint32_t>(b, 8);
  if (r.version_ != kFormatVersion)
    Fail("{}: model format version {} is not supported (this build reads version {})", source,
         r.version_, kFormatVersion);
  const auto count = ReadLe<std::uint32_t>(b, 12);
  const auto declared = ReadLe<std::uint64_t>(b, 16);
  if (declared > n) Fail("{}: truncated: {} bytes, header says {}", source, n, declared);
  if (declared < n) Fail("{}: {} bytes, header says {} (trailing data)", source, n, declared);
  const std::size_t body_end = n - kTrailerBytes;
  const auto stored_crc = ReadLe<std::uint32_t>(b, body_end);
  if (Crc32(b.substr(0, body_end)) != stored_crc)
    Fail("{}: checksum mismatch, the file is corrupted", source);
  if (count > (body_end - kHeaderBytes) / kMinSectionBytes)
    Fail("{}: header claims {} sections, more than {} bytes can hold", source, count, n);

  std::size_t at = kHeaderBytes;
  for (std::uint32_t i = 0; i < count; ++i) {
    if (body_end - at < kMinSectionBytes) Fail("{}: section {} header runs past the end", source, i);
    const auto name_len = ReadLe<std::uint32_t>(b, at);
    at += 4;
    if (name_len == 0 || name_len > kMaxNameBytes || name_len > body_end - at - 9)
      Fail("{}: section {} has an invalid name length {}", source, i, name_len);
    std::string name(b.substr(at, name_len));
    at += name_len;
    if (!IsValidUtf8(name)) Fail("{}: section {} name is not valid UTF-8", source, i);
    const auto tag = static_cast<std::uint8_t>(b[at]);
    at += 1;
    const std::string where = source + ": section '" + name + "'";
    if (!IsKnownSectionType(tag)) Fail("{}: unknown section type {}", where, tag);
    const auto length = ReadLe<std::uint64_t>(b, at);
    at += 8;
    if (length > body_end - at)
      Fail("{}: payload of {} bytes runs past the end of the file", where, length);
    const auto type = static_cast<SectionType>(tag);
    CheckPayload(b.substr(at, length), type, where);
    if (!r.index_.emplace(name, Entry{type, at, static_cast<std::size_t>(length)}).second)
      Fail("{}: appears twice", where);
    r.order_.push_back(std::move(name));
    at += length;
  }
  if (at != body_end) Fail("{}: {} stray bytes after the last section", source, body_end - at);
  return r;
}

std::vector<std::string> ModelReader::Names() const { return order_; }

SectionType ModelReader::TypeOf(const std::string& name) const {
  auto it = index_.find(name);
  if (it == index_.end()) Fail("{}: section '{}' missing", source_, name);
  return it->second.type;
}

std::string_view ModelReader::Payload(const std::string& name, SectionType expected) const {
  const SectionType actual = TypeOf(name);
  if (actual != expected)
    Fail("{}: section '{}' is {}, expected {}", source_, name, SectionTypeName(actual),
         SectionTypeName(expected));
  const Entry& e = index_.at(name);
  return std::string_view(bytes_).substr(e.offset, e.length);
}

Eigen::MatrixXd ModelReader::GetMatrix(const std::string& name) const {
  const std::string_view p = Payload(name, SectionType::kMatrixF64);
  const auto rows = static_cast<Eigen::Index>(ReadLe<std::uint64_t>(p, 0));
  const auto cols = static_cast<Eigen::Index>(ReadLe<std::uint64_t>(p, 8));
  Eigen::MatrixXd m(rows, cols);
  std::size_t k = 16;
  for (Eigen::Index r = 0; r < rows; ++r)
    for (Eigen::Index c = 0; c < cols; ++c, k += 8) m(r, c) = ReadDouble(p, k);
  return m;
}

std::string ModelReader::GetString(const std::string& name) const {
  return std::string(Payload(name, SectionType::kString));
}

std::vector<std::string> ModelReader::GetLines(const std::string& name) const {
  const std::string joined = GetString(name);
  std::vector<std::string> lines;
  if (joined.empty()) return lines;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = joined.find('\n', start);
    lines.push_back(joined.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return lines;
}

nlohmann::json ModelReader::GetJson(const std::string& name) const {
  return nlohmann::json::parse(Payload(name, SectionType::kJson));
}

std::vector<std::uint8_t> ModelReader::GetBytes(const std::string& name) const {
  const std::string_view p = Payload(name, SectionType::kBytes);
  return std::vector<std::uint8_t>(p.begin(), p.end());
}

std::vector<std::int64_t> ModelReader::GetInts(const std::string& name) const {
  const std::string_view p = Payload(name, SectionType::kVectorI64);
  std::vector<std::int64_t> out(p.size() / 8);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = static_cast<std::int64_t>(ReadLe<std::uint64_t>(p, 8 * i));
  return out;
}

}  // namespace vox::model
