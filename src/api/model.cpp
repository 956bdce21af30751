// voxface::Model: a loaded .vxf behind a shared pointer.
#include <memory>
#include <string>
#include <vector>

#include "api/internal.h"
#include "audio/audio_source.h"
#include "core/log.h"
#include "features/feature_config_json.h"
#include "runtime/voice_adaptation.h"

namespace voxface {
namespace {

std::shared_ptr<const Model::Impl> MakeImpl(std::string name, vox::model::VoxfaceModel model) {
  auto impl = std::make_shared<Model::Impl>();
  impl->name = std::move(name);
  impl->model = std::move(model);
  return impl;
}

}  // namespace

// The bytes of models/default.vxf, linked in by default_model.cpp.
std::string DefaultModelBytes();

Model::Model(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

Model Model::Load(const std::string& path) {
  return detail::Guard([&] { return Model(MakeImpl(path, vox::model::LoadModel(path))); });
}

Model Model::FromBytes(const void* data, std::size_t size, const std::string& name) {
  return detail::Guard([&] {
    if (data == nullptr && size > 0) vox::Fail("{}: no model bytes", name);
    std::string bytes(static_cast<const char*>(data), size);
    return Model(MakeImpl(name, vox::model::ParseModel(std::move(bytes), name)));
  });
}

Model Model::Default() {
  // Parsed once: every caller shares the same loaded model.
  static const Model model = detail::Guard(
      [] { return Model(MakeImpl("<default>", vox::model::ParseModel(DefaultModelBytes(), "<default model>"))); });
  return model;
}

Model Model::AdaptedTo(const std::vector<std::string>& audio_paths) const {
  return detail::Guard([&] {
    std::vector<std::unique_ptr<vox::audio::AudioSource>> audio;
    for (const std::string& path : audio_paths) audio.push_back(vox::audio::OpenAudio(path, {}));
    const vox::runtime::VoiceAdaptation a = vox::runtime::AdaptToVoice(impl_->model, audio);
    vox::LogInfo("adapt: warp {:.2f}: median pitch {:.0f} Hz over {:.1f} s voiced of {:.1f} s, the model's "
                 "speaker {:.0f} Hz; fMLLR over {} frames: {:.2f} -> {:.2f} nats a frame",
                 a.warp, a.median_f0_hz, a.voiced_seconds, a.seconds, a.reference_f0_hz, a.transform_frames,
                 a.log_likelihood_before, a.log_likelihood_after);
    return Model(MakeImpl(impl_->name, vox::runtime::Adapted(impl_->model, a)));
  });
}

double Model::warp() const {
  return detail::Guard([&] { return vox::runtime::StoredWarp(impl_->model); });
}

bool Model::phonetic() const {
  return detail::Guard([&] { return vox::features::FeatureConfigFromJson(impl_->model.feature_config).phonetic; });
}

const std::string& Model::name() const { return impl_->name; }
FrameRate Model::fps() const { return {impl_->model.frame_rate.num, impl_->model.frame_rate.den}; }
const std::vector<std::string>& Model::point_names() const { return impl_->model.face_space.point_names(); }
int Model::components() const { return impl_->model.face_space.components(); }
int Model::states() const { return impl_->model.vocal.States(); }
std::string Model::provenance_json() const { return impl_->model.provenance.dump(); }

void Model::Save(const std::string& path) const {
  detail::Guard([&] { vox::model::SaveModel(impl_->model, path); });
}

std::string Model::ToBytes() const {
  return detail::Guard([&] { return vox::model::SerializeModel(impl_->model); });
}

}  // namespace voxface
