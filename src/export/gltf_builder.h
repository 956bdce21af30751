// A glTF 2.0 document with one binary buffer (Khronos glTF 2.0 spec §3.6): buffer views packed
// 4-byte aligned, accessors with the min / max the spec requires for positions and animation
// times, and the two containers — .glb (§4: a 12-byte header, a JSON chunk padded with spaces,
// a BIN chunk padded with zeros) and .gltf (the buffer inline as a base64 data: URI).
#pragma once

#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vox::exporting {

class GltfBuilder {
 public:
  // Buffer view targets (§3.6.2.4): vertex attributes, indices, or neither (images, animation).
  enum class Target { kNone = 0, kVertices = 34962, kIndices = 34963 };

  // The document's JSON; the caller adds meshes, materials, nodes, ... ("buffers",
  // "bufferViews" and "accessors" are the builder's).
  nlohmann::json& json() { return json_; }

  // Appends bytes as a new buffer view; returns its index.
  int AddView(std::span<const std::uint8_t> bytes, Target target);
  // `values` holds count x components floats (components 1: SCALAR, 2: VEC2, 3: VEC3); with
  // `bounds`, per-component min and max are written. Returns the accessor's index.
  int AddFloats(std::span<const float> values, int components, bool bounds, Target target);
  // Triangle indices, as unsigned 16-bit where every index fits, else 32-bit.
  int AddIndices(std::span<const std::uint32_t> indices);

  void WriteGlb(std::ostream& out);
  void WriteGltf(std::ostream& out);

 private:
  void Finish(bool binary);

  nlohmann::json json_ = nlohmann::json::object();
  std::vector<std::uint8_t> buffer_;
};

}  // namespace vox::exporting
