#include "export/gltf_builder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "core/base64.h"
#include "core/error.h"

namespace vox::exporting {
namespace {

const char* TypeName(int components) {
  switch (components) {
    case 1: return "SCALAR";
    case 2: return "VEC2";
    case 3: return "VEC3";
    case 4: return "VEC4";
  }
  Fail("glTF: {} components per element", components);
}

void PutU32(std::ostream& out, std::uint32_t v) {
  const char b[4] = {static_cast<char>(v & 0xff), static_cast<char>((v >> 8) & 0xff),
                     static_cast<char>((v >> 16) & 0xff), static_cast<char>((v >> 24) & 0xff)};
  out.write(b, 4);
}

}  // namespace

int GltfBuilder::AddView(std::span<const std::uint8_t> bytes, Target target) {
  // Every view starts 4-byte aligned, so any accessor's component type is aligned (§3.6.2.4).
  buffer_.resize((buffer_.size() + 3) / 4 * 4, 0);
  nlohmann::json view = {{"buffer", 0}, {"byteOffset", buffer_.size()}, {"byteLength", bytes.size()}};
  if (target != Target::kNone) view["target"] = static_cast<int>(target);
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  json_["bufferViews"].push_back(view);
  return static_cast<int>(json_["bufferViews"].size()) - 1;
}

int GltfBuilder::AddFloats(std::span<const float> values, int components, bool bounds, Target target) {
  if (components < 1 || values.size() % static_cast<std::size_t>(components) != 0 || values.empty())
    Fail("glTF: {} floats are not whole {}-component elements", values.size(), components);
  const std::size_t count = values.size() / static_cast<std::size_t>(components);
  // Little-endian floats: the machine's layout on every platform voxface builds for.
  std::vector<std::uint8_t> bytes(values.size() * sizeof(float));
  std::memcpy(bytes.data(), values.data(), bytes.size());
  nlohmann::json accessor = {{"bufferView", AddView(bytes, target)}, {"componentType", 5126},
                             {"count", count}, {"type", TypeName(components)}};
  if (bounds) {
    std::vector<float> lo(static_cast<std::size_t>(components), std::numeric_limits<float>::max());
    std::vector<float> hi(static_cast<std::size_t>(components), std::numeric_limits<float>::lowest());
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::size_t c = i % static_cast<std::size_t>(components);
      if (!std::isfinite(values[i])) Fail("glTF: a non-finite value in an accessor");
      lo[c] = std::min(lo[c], values[i]);
      hi[c] = std::max(hi[c], values[i]);
    }
    accessor["min"] = lo;
    accessor["max"] = hi;
  }
  json_["accessors"].push_back(accessor);
  return static_cast<int>(json_["accessors"].size()) - 1;
}

int GltfBuilder::AddIndices(std::span<const std::uint32_t> indices) {
  if (indices.empty()) Fail("glTF: no indices");
  const bool narrow = *std::max_element(indices.begin(), indices.end()) < 65535;  // 65535 is reserved
  std::vector<std::uint8_t> bytes;
  for (const std::uint32_t i : indices)
    for (std::size_t b = 0; b < (narrow ? 2u : 4u); ++b) bytes.push_back(static_cast<std::uint8_t>(i >> (8 * b)));
  json_["accessors"].push_back({{"bufferView", AddView(bytes, Target::kIndices)},
                                {"componentType", narrow ? 5123 : 5125},
                                {"count", indices.size()},
                                {"type", "SCALAR"}});
  return static_cast<int>(json_["accessors"].size()) - 1;
}

void GltfBuilder::Finish(bool binary) {
  buffer_.resize((buffer_.size() + 3) / 4 * 4, 0);
  nlohmann::json buffer = {{"byteLength", buffer_.size()}};
  if (!binary) {
    std::ostringstream uri;
    uri << "data:application/octet-stream;base64,";
    WriteBase64(buffer_, uri);
    buffer["uri"] = uri.str();
  }
  json_["buffers"] = nlohmann::json::array({buffer});
}

void GltfBuilder::WriteGlb(std::ostream& out) {
  Finish(true);
  std::string text = json_.dump();
  text.resize((text.size() + 3) / 4 * 4, ' ');
  const auto total = 12 + 8 + text.size() + 8 + buffer_.size();
  if (total > std::numeric_limits<std::uint32_t>::max()) Fail("glTF: {} bytes is past the .glb limit of 4 GiB", total);
  out.write("glTF", 4);
  PutU32(out, 2);
  PutU32(out, static_cast<std::uint32_t>(total));
  PutU32(out, static_cast<std::uint32_t>(text.size()));
  out.write("JSON", 4);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  PutU32(out, static_cast<std::uint32_t>(buffer_.size()));
  out.write("BIN\0", 4);
  out.write(reinterpret_cast<const char*>(buffer_.data()), static_cast<std::streamsize>(buffer_.size()));
}

void GltfBuilder::WriteGltf(std::ostream& out) {
  Finish(false);
  out << json_.dump(1) << '\n';
}

}  // namespace vox::exporting
