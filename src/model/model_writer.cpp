#include "model/model_writer.h"

#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "model/byte_io.h"

namespace vox::model {
namespace {

// JSON has no NaN/Inf; nlohmann would silently dump them as null, so refuse them up front.
void RequireFiniteJson(const nlohmann::json& value, const std::string& name) {
  if (value.is_number_float() && !std::isfinite(value.get<double>()))
    Fail("model section '{}': JSON holds a NaN or Inf number", name);
  if (value.is_structured())
    for (const auto& child : value) RequireFiniteJson(child, name);
}

}  // namespace

void ModelWriter::Add(const std::string& name, SectionType type, std::string payload) {
  if (name.empty()) Fail("model section name is empty");
  if (name.size() > kMaxNameBytes)
    Fail("model section '{}...': name longer than {} bytes", name.substr(0, 32), kMaxNameBytes);
  if (!IsValidUtf8(name)) Fail("model section name is not valid UTF-8");
  for (const auto& s : sections_)
    if (s.name == name) Fail("model section '{}' put twice", name);
  sections_.push_back({name, type, std::move(payload)});
}

void ModelWriter::Put(const std::string& name, const Eigen::MatrixXd& matrix) {
  for (Eigen::Index r = 0; r < matrix.rows(); ++r)
    for (Eigen::Index c = 0; c < matrix.cols(); ++c)
      if (!std::isfinite(matrix(r, c)))
        Fail("model section '{}': matrix holds NaN or Inf at row {}, column {}", name, r, c);
  std::string payload;
  payload.reserve(16 + 8 * static_cast<std::size_t>(matrix.size()));
  AppendLe(payload, static_cast<std::uint64_t>(matrix.rows()));
  AppendLe(payload, static_cast<std::uint64_t>(matrix.cols()));
  for (Eigen::Index r = 0; r < matrix.rows(); ++r)  // row-major: row t is frame t (glossary.h)
    for (Eigen::Index c = 0; c < matrix.cols(); ++c) AppendDouble(payload, matrix(r, c));
  Add(name, SectionType::kMatrixF64, std::move(payload));
}

void ModelWriter::Put(const std::string& name, const std::string& text) {
  if (!IsValidUtf8(text)) Fail("model section '{}': string is not valid UTF-8", name);
  Add(name, SectionType::kString, text);
}

void ModelWriter::PutLines(const std::string& name, const std::vector<std::string>& lines) {
  std::string joined;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find('\n') != std::string::npos)
      Fail("model section '{}': entry '{}' contains a newline", name, lines[i]);
    if (i > 0) joined += '\n';
    joined += lines[i];
  }
  Put(name, joined);
}

void ModelWriter::PutJson(const std::string& name, const nlohmann::json& value) {
  RequireFiniteJson(value, name);
  Add(name, SectionType::kJson, value.dump());
}

void ModelWriter::PutBytes(const std::string& name, const std::vector<std::uint8_t>& bytes) {
  Add(name, SectionType::kBytes, std::string(bytes.begin(), bytes.end()));
}

void ModelWriter::PutInts(const std::string& name, const std::vector<std::int64_t>& values) {
  std::string payload;
  payload.reserve(8 * values.size());
  for (std::int64_t v : values) AppendLe(payload, static_cast<std::uint64_t>(v));
  Add(name, SectionType::kVectorI64, std::move(payload));
}

std::string ModelWriter::Serialize() const {
  std::size_t total = kHeaderBytes + kTrailerBytes;
  for (const auto& s : sections_) total += 4 + s.name.size() + 1 + 8 + s.payload.size();
  std::string out;
  out.reserve(total);
  out.append(kMagic);
  AppendLe(out, kFormatVersion);
  AppendLe(out, static_cast<std::uint32_t>(sections_.size()));
  // The total size lets a reader tell a truncated file from a corrupted one before the CRC.
  AppendLe(out, static_cast<std::uint64_t>(total));
  for (const auto& s : sections_) {
    AppendLe(out, static_cast<std::uint32_t>(s.name.size()));
    out.append(s.name);
    out.push_back(static_cast<char>(s.type));
    AppendLe(out, static_cast<std::uint64_t>(s.payload.size()));
    out.append(s.payload);
  }
  AppendLe(out, Crc32(out));
  VOX_ASSERT(out.size() == total);
  return out;
}

void ModelWriter::Save(const std::filesystem::path& path) const {
  const std::string image = Serialize();
  AtomicFile file(path);
  file.stream().write(image.data(), static_cast<std::streamsize>(image.size()));
  file.Commit();
}

}  // namespace vox::model
