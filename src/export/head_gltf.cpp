#include "export/head_gltf.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "controls/arkit.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "export/gltf_builder.h"

namespace vox::exporting {
namespace {

// glTF's frame: metres, y up, +z toward the viewer; the image frame has pixels, y down, z away.
// Canonical units are about centimetres (canonical_face.h), so scale x 100 px make a metre.
struct GlFrame {
  Eigen::RowVector3d origin;
  double per_metre;
  Eigen::RowVector3f Point(const Eigen::RowVector3d& x) const { return Vector(x - origin); }
  Eigen::RowVector3f Vector(const Eigen::RowVector3d& d) const {
    return Eigen::RowVector3f(static_cast<float>(d(0) / per_metre), static_cast<float>(-d(1) / per_metre),
                              static_cast<float>(-d(2) / per_metre));
  }
};

std::vector<float> Flatten(const Eigen::MatrixX3d& x, const GlFrame& f, bool points) {
  std::vector<float> out;
  out.reserve(static_cast<std::size_t>(x.rows()) * 3);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const Eigen::RowVector3f v = points ? f.Point(x.row(i)) : f.Vector(x.row(i));
    out.insert(out.end(), {v(0), v(1), v(2)});
  }
  return out;
}

// Area-weighted vertex normals of glTF-wound (counter-clockwise from the front) triangles;
// `toward_viewer` turns each toward +z (the cavity, seen from either side).
void AddNormals(const std::vector<float>& p, const std::vector<std::array<std::uint32_t, 3>>& tris,
                bool toward_viewer, std::vector<Eigen::Vector3f>& n) {
  const auto at = [&](std::uint32_t i) { return Eigen::Vector3f(p[3 * i], p[3 * i + 1], p[3 * i + 2]); };
  std::vector<Eigen::Vector3f> acc(n.size(), Eigen::Vector3f::Zero());
  std::vector<bool> touched(n.size(), false);
  for (const auto& t : tris) {
    const Eigen::Vector3f c = (at(t[1]) - at(t[0])).cross(at(t[2]) - at(t[0]));
    for (const std::uint32_t v : t) {
      acc[v] += c;
      touched[v] = true;
    }
  }
  for (std::size_t v = 0; v < n.size(); ++v) {
    if (!touched[v] || !n[v].isZero()) continue;
    Eigen::Vector3f u = acc[v].norm() > 0 ? acc[v].normalized() : Eigen::Vector3f(0, 0, 1);
    if (toward_viewer && u.z() < 0) u = -u;
    n[v] = u;
  }
}

std::vector<float> Linear(const std::array<double, 3>& srgb, float alpha) {
  std::vector<float> out;
  for (const double c : srgb) {
    const double v = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    out.push_back(static_cast<float>(v));
  }
  out.push_back(alpha);
  return out;
}

}  // namespace

void WriteHeadGltf(const head::Head& head, const std::vector<std::uint8_t>& png, const head::HeadClip& clip,
                   const GltfOptions& options, std::ostream& out) {
  WriteHeadGltf(head, png, head::ComputeMorphTargets(head, clip), clip.fps, options, out);
}

void WriteHeadGltf(const head::Head& head, const std::vector<std::uint8_t>& png, const head::MorphTargets& morph, double fps,
                   const GltfOptions& options, std::ostream& out) {
  if (png.empty()) Fail("the model has no reference image to texture the head with");
  if (!(fps > 0 && std::isfinite(fps))) Fail("frame rate {} is not positive", fps);
  const int n = head.face_vertices, v = head.vertices();
  GlFrame frame{Eigen::RowVector3d(morph.base.col(0).head(n).mean(), morph.base.col(1).head(n).mean(),
                                   morph.base.col(2).head(n).mean()),
                100.0 * head.scale};

  GltfBuilder g;
  nlohmann::json& j = g.json();
  j["asset"] = {{"version", "2.0"}, {"generator", options.generator}};
  if (!options.copyright.empty()) j["asset"]["copyright"] = options.copyright;
  j["extensionsUsed"] = {"KHR_materials_unlit"};

  const std::vector<float> positions = Flatten(morph.base, frame, true);
  // Image-frame windings are counter-clockwise on a y-down screen; y up reverses them.
  std::vector<std::array<std::uint32_t, 3>> face, cavity;
  for (const auto& t : head.face_triangles)
    face.push_back({static_cast<std::uint32_t>(t[0]), static_cast<std::uint32_t>(t[2]), static_cast<std::uint32_t>(t[1])});
  for (const auto& t : head.cavity_triangles)
    cavity.push_back({static_cast<std::uint32_t>(t[0]), static_cast<std::uint32_t>(t[2]), static_cast<std::uint32_t>(t[1])});
  std::vector<Eigen::Vector3f> normal(static_cast<std::size_t>(v), Eigen::Vector3f::Zero());
  AddNormals(positions, face, false, normal);
  AddNormals(positions, cavity, true, normal);
  std::vector<float> normals, uv, colour;
  for (int i = 0; i < v; ++i) {
    normals.insert(normals.end(), {normal[i].x(), normal[i].y(), normal[i].z()});
    uv.insert(uv.end(), {static_cast<float>(head.uv(i, 0)), static_cast<float>(head.uv(i, 1))});
    const double shade = i < n ? 1.0 : std::pow(head.cavity_shade(i - n), 2.2);  // linear
    colour.insert(colour.end(), 3, static_cast<float>(shade));
  }
  using Target = GltfBuilder::Target;
  nlohmann::json attributes = {{"POSITION", g.AddFloats(positions, 3, true, Target::kVertices)},
                               {"NORMAL", g.AddFloats(normals, 3, false, Target::kVertices)},
                               {"TEXCOORD_0", g.AddFloats(uv, 2, false, Target::kVertices)},
                               {"COLOR_0", g.AddFloats(colour, 3, false, Target::kVertices)}};
  nlohmann::json targets = nlohmann::json::array();
  for (const Eigen::MatrixX3d& shape : morph.shapes)
    targets.push_back({{"POSITION", g.AddFloats(Flatten(shape, frame, false), 3, true, Target::kVertices)}});
  const auto indices = [&](const std::vector<std::array<std::uint32_t, 3>>& tris) {
    std::vector<std::uint32_t> flat;
    for (const auto& t : tris) flat.insert(flat.end(), t.begin(), t.end());
    return g.AddIndices(flat);
  };
  nlohmann::json face_primitive = {{"attributes", attributes}, {"indices", indices(face)}, {"material", 0}};
  // The inside has no texture: the same vertices without their texture coordinates.
  nlohmann::json cavity_attributes = attributes;
  cavity_attributes.erase("TEXCOORD_0");
  nlohmann::json cavity_primitive = {{"attributes", cavity_attributes}, {"indices", indices(cavity)}, {"material", 1}};
  if (!targets.empty()) {
    face_primitive["targets"] = targets;
    cavity_primitive["targets"] = targets;
  }
  nlohmann::json mesh = {{"name", "voxface_head"}, {"primitives", {face_primitive, cavity_primitive}}};
  if (!targets.empty()) {
    mesh["weights"] = std::vector<float>(morph.names.size(), 0.0f);
    mesh["extras"] = {{"targetNames", morph.names}};
  }
  // Spelled out: from a braced list of one json, GCC builds an array and clang copies the object.
  j["meshes"] = nlohmann::json::array({mesh});
  j["images"] = {{{"bufferView", g.AddView(png, Target::kNone)}, {"mimeType", "image/png"}, {"name", "reference"}}};
  j["samplers"] = {{{"magFilter", 9729}, {"minFilter", 9729}, {"wrapS", 33071}, {"wrapT", 33071}}};
  j["textures"] = {{{"sampler", 0}, {"source", 0}}};
  const nlohmann::json unlit = {{"KHR_materials_unlit", nlohmann::json::object()}};
  j["materials"] = {
      {{"name", "face"},
       {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}},
       {"extensions", unlit}},
      {{"name", "mouth"},
       {"pbrMetallicRoughness",
        {{"baseColorFactor", Linear(options.interior, 1.0f)}, {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}},
       {"doubleSided", true},
       {"extensions", unlit}}};
  j["nodes"] = {{{"name", "voxface_head"}, {"mesh", 0}}};
  j["scenes"] = {{{"name", "voxface"}, {"nodes", {0}}}};
  j["scene"] = 0;
  if (!targets.empty()) {
    const Eigen::Index T = morph.weights.rows();
    std::vector<float> times(static_cast<std::size_t>(T));
    for (Eigen::Index t = 0; t < T; ++t) times[static_cast<std::size_t>(t)] = static_cast<float>(static_cast<double>(t) / fps);
    // Output: for each keyframe, one weight per target (glTF §3.11.2).
    const auto& w = morph.weights;
    const int input = g.AddFloats(times, 1, true, Target::kNone);
    const int output = g.AddFloats(std::span<const float>(w.data(), static_cast<std::size_t>(w.size())), 1, false,
                                   Target::kNone);
    j["animations"] = {{{"name", "speech"},
                        {"samplers", {{{"input", input}, {"output", output}, {"interpolation", "LINEAR"}}}},
                        {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}}};
  }
  if (options.binary)
    g.WriteGlb(out);
  else
    g.WriteGltf(out);
}

namespace {

// Width and height from a PNG's IHDR chunk (PNG spec §11.2.2), which must come first.
std::pair<int, int> PngSize(const std::vector<std::uint8_t>& png) {
  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const auto be32 = [&](std::size_t at) {
    return (std::uint32_t{png[at]} << 24) | (std::uint32_t{png[at + 1]} << 16) | (std::uint32_t{png[at + 2]} << 8) |
           std::uint32_t{png[at + 3]};
  };
  if (png.size() < 24 || !std::equal(kSignature, kSignature + 8, png.begin()) ||
      !std::equal(png.begin() + 12, png.begin() + 16, "IHDR"))
    Fail("the model's reference image is not a PNG");
  const std::uint32_t w = be32(16), h = be32(20);
  if (w == 0 || h == 0 || w > 16384 || h > 16384) Fail("the model's reference image is {}x{}", w, h);
  return {static_cast<int>(w), static_cast<int>(h)};
}

constexpr const char* kMeshCredit =
    "Head mesh derived from MediaPipe's canonical face model (Copyright 2020 The MediaPipe Authors, Apache "
    "License 2.0). ";

// The texture is a frame of the training video: the data's credit travels with it (the model
// keeps the corpus's ATTRIBUTION.md text in its provenance).
std::string TextureCredit(const nlohmann::json& provenance) {
  std::string out = "Texture: a frame of the video the model was trained on.";
  if (const auto it = provenance.find("data_credit"); it != provenance.end() && it->is_array())
    for (const auto& credit : *it)
      if (credit.is_string()) {
        std::string text = credit.get<std::string>();
        std::replace(text.begin(), text.end(), '\n', ' ');
        out += " " + text;
      }
  return out;
}

// "glb" / "gltf" (`-o x.glb`): the model's 3D head with morph targets animated by the motion, in
// the runtime library: fitting and writing need only Eigen, and the texture is the model's
// reference PNG as it is stored.
class GltfFormat final : public Format {
 public:
  explicit GltfFormat(bool binary) : binary_(binary) {}
  std::string name() const override { return binary_ ? "glb" : "gltf"; }
  std::vector<std::string> extensions() const override { return {binary_ ? ".glb" : ".gltf"}; }
  Needs needs() const override { return {.model = true, .controls = controls::kBlendshapes}; }
  void Write(const ExportRequest& r, const std::filesystem::path& path) const override {
    // Everything before the file opens fails naming it; AtomicFile names it itself.
    head::Head head;
    head::HeadClip clip;
    head::MorphTargets morph;
    GltfOptions options;
    WithContext(path.string(), [&] {
      if (r.model == nullptr) Fail("the 3D head needs the model (its reference face)");
      const model::VoxfaceModel& m = *r.model;
      if (m.reference_png.empty()) Fail("the model has no reference face image to make the head from");
      const auto [width, height] = PngSize(m.reference_png);
      head = head::FitHead(m.face_space.point_names(), m.reference_points, width, height);
      const runtime::Animation& a = *r.animation;
      const controls::Controls& c = r.controls(controls::kBlendshapes);
      clip.fps = a.frame_rate.value();
      clip.points = &a.points;
      // The blendshapes the model drives; the undriven ones are always 0.
      const std::vector<std::string>& names = controls::ArkitNames();
      std::vector<Eigen::Index> driven;
      for (std::size_t k = 0; k < names.size(); ++k)
        if (std::find(c.undriven.begin(), c.undriven.end(), names[k]) == c.undriven.end()) {
          driven.push_back(static_cast<Eigen::Index>(k));
          clip.blendshape_names.push_back(names[k]);
        }
      clip.blendshapes.resize(a.frames(), static_cast<Eigen::Index>(driven.size()));
      for (std::size_t k = 0; k < driven.size(); ++k)
        clip.blendshapes.col(static_cast<Eigen::Index>(k)) = c.blendshapes.col(driven[k]);
      options.binary = binary_;
      options.generator = std::string("voxface ") + VOX_VERSION;
      options.copyright = kMeshCredit + TextureCredit(m.provenance);
      // The targets now, so a motion they cannot carry fails before the file is opened.
      morph = head::ComputeMorphTargets(head, clip);
    });
    AtomicFile file(path);
    WriteHeadGltf(head, r.model->reference_png, morph, clip.fps, options, file.stream());
    file.Commit();
  }

 private:
  bool binary_;
};

}  // namespace

std::shared_ptr<const Format> MakeGltfFormat(bool binary) { return std::make_shared<GltfFormat>(binary); }

}  // namespace vox::exporting
