#include "head/canonical_face.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "core/embedded_file.h"
#include "core/error.h"

// VOX_CANONICAL_FACE_FILE comes from src/CMakeLists.txt, with OBJECT_DEPENDS on the file.
VOX_EMBED_FILE(EmbeddedCanonicalFace, VOX_CANONICAL_FACE_FILE)

namespace vox::head {
namespace {

std::vector<std::string_view> Fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

double Number(std::string_view field, const std::string& where) {
  // strtod needs a terminated string; fields are short.
  const std::string text(field);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) Fail("{}: '{}' is not a finite number", where, text);
  return v;
}

int VertexIndex(std::string_view corner, int vertices, const std::string& where) {
  const std::string_view head = corner.substr(0, corner.find('/'));
  int index = 0;
  const auto [end, ec] = std::from_chars(head.data(), head.data() + head.size(), index);
  if (ec != std::errc() || end != head.data() + head.size()) Fail("{}: bad face corner '{}'", where, std::string(corner));
  // OBJ indices are 1-based; negative ones count back from the last vertex.
  const int zero_based = index > 0 ? index - 1 : vertices + index;
  if (index == 0 || zero_based < 0 || zero_based >= vertices)
    Fail("{}: face corner {} is not one of the {} vertices before it", where, index, vertices);
  return zero_based;
}

}  // namespace

FaceMesh ParseObj(std::string_view text, const std::string& source) {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  int line_number = 0;
  while (!text.empty()) {
    const std::size_t eol = text.find('\n');
    const std::string_view line = text.substr(0, eol);
    text = eol == std::string_view::npos ? std::string_view() : text.substr(eol + 1);
    ++line_number;
    const std::vector<std::string_view> f = Fields(line);
    if (f.empty()) continue;
    const std::string where = source + ":" + std::to_string(line_number);
    if (f[0] == "v") {
      if (f.size() < 4) Fail("{}: a vertex needs 3 coordinates", where);
      vertices.emplace_back(Number(f[1], where), Number(f[2], where), Number(f[3], where));
    } else if (f[0] == "f") {
      if (f.size() != 4) Fail("{}: only triangles are supported ({} corners)", where, f.size() - 1);
      const int n = static_cast<int>(vertices.size());
      triangles.push_back({VertexIndex(f[1], n, where), VertexIndex(f[2], n, where), VertexIndex(f[3], n, where)});
    }
  }
  if (triangles.empty()) Fail("{}: no triangles", source);
  FaceMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (std::size_t i = 0; i < vertices.size(); ++i) mesh.vertices.row(static_cast<Eigen::Index>(i)) = vertices[i];
  mesh.triangles = std::move(triangles);
  return mesh;
}

const FaceMesh& CanonicalFace() {
  static const FaceMesh mesh = ParseObj(EmbeddedCanonicalFace(), "canonical_face_model.obj");
  return mesh;
}

}  // namespace vox::head
