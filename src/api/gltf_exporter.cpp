// .glb / .gltf: the model's 3D head with morph targets animated by the motion (head/head_gltf.h,
// docs/head3d.md), in the runtime library: fitting and writing need only Eigen, and the
// texture is the model's reference PNG as it is stored.
#include <algorithm>
#include <filesystem>

#include "api/api_impl.h"
#include "controls/arkit.h"
#include "core/atomic_file.h"
#include "head/head_fit.h"
#include "head/head_gltf.h"

namespace voxface {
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
    vox::Fail("the model's reference image is not a PNG");
  const std::uint32_t w = be32(16), h = be32(20);
  if (w == 0 || h == 0 || w > 16384 || h > 16384) vox::Fail("the model's reference image is {}x{}", w, h);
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

class GltfExporter final : public Exporter {
 public:
  explicit GltfExporter(bool binary) : binary_(binary) {}
  std::string name() const override { return binary_ ? "glb" : "gltf"; }
  std::vector<std::string> extensions() const override { return {binary_ ? ".glb" : ".gltf"}; }
  void Write(const Motion& motion, const ExportContext& context, const std::string& path) const override {
    detail::Guard([&] {
      // Everything before the file opens fails naming it; AtomicFile names it itself.
      vox::head::Head head;
      vox::head::HeadClip clip;
      vox::head::MorphTargets morph;
      vox::head::GltfOptions options;
      const vox::model::VoxfaceModel* model = nullptr;
      vox::WithContext(path, [&] {
        if (context.model == nullptr) vox::Fail("the 3D head needs the model (its reference face)");
        const vox::model::VoxfaceModel& m = context.model->impl().model;
        model = &m;
        if (m.reference_png.empty()) vox::Fail("the model has no reference face image to make the head from");
        const auto [width, height] = PngSize(m.reference_png);
        head = vox::head::FitHead(m.face_space.point_names(), m.reference_points, width, height);
        const vox::runtime::Animation& a = motion.impl().animation;
        const vox::controls::Controls& c = motion.impl().controls;
        clip.fps = a.frame_rate.value();
        clip.points = &a.points;
        // The blendshapes the model drives; the undriven ones are always 0.
        const std::vector<std::string>& names = vox::controls::ArkitNames();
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
        morph = vox::head::ComputeMorphTargets(head, clip);
      });
      vox::AtomicFile file(path);
      vox::head::WriteHeadGltf(head, model->reference_png, morph, clip.fps, options, file.stream());
      file.Commit();
    });
  }

 private:
  bool binary_;
};

}  // namespace

namespace detail {
std::shared_ptr<const Exporter> MakeGltfExporter(bool binary) { return std::make_shared<GltfExporter>(binary); }
}  // namespace detail

}  // namespace voxface
