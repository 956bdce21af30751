// voxface::Evaluate: TR-98-20 §3.1's table (pipeline/evaluate.h) behind the public API, as
// `voxface eval` runs it.
#include <memory>

#include "api/internal.h"
#include "api_train/train_impl.h"
#include "core/atomic_file.h"

namespace voxface {

Evaluation::Evaluation() : impl_(std::make_unique<Impl>()) {}
Evaluation::Evaluation(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Evaluation::~Evaluation() = default;
Evaluation::Evaluation(Evaluation&& other) noexcept : impl_(std::move(other.impl_)) {}
Evaluation& Evaluation::operator=(Evaluation&& other) noexcept {
  impl_ = std::move(other.impl_);
  return *this;
}

std::string Evaluation::table() const { return impl_->report.Table(); }
std::string Evaluation::json() const { return impl_->report.ToJson().dump(2) + "\n"; }
void Evaluation::Save(const std::string& path) const {
  detail::Guard([&] { vox::WriteFileAtomically(path, json()); });
}

Evaluation Evaluate(const Model& model, const std::vector<ClipInput>& clips, const EvaluateOptions& options) {
  return Evaluate(model, clips, options, {});
}

Evaluation Evaluate(const Model& model, const std::vector<ClipInput>& clips, const EvaluateOptions& options,
                    const ProgressCallback& progress) {
  return detail::Guard([&] {
    const vox::model::VoxfaceModel& m = model.impl().model;
    vox::pipeline::EvaluateOptions o;
    o.metrics = vox::pipeline::MetricsFor(m.face_space.point_names());
    o.baselines = options.baselines;
    o.animate.soft = options.soft;  // the vocal rows synthesised as `voxface animate --soft` does
    o.animate.trajectory.velocity_weight = options.velocity_weight;
    o.animate.adapt = options.adapt;
    o.animate.phonetic_weight = options.phonetic_weight;
    o.live_lags = options.live_lags;
    o.progress = detail::Reporter(progress);
    std::vector<vox::pipeline::ClipInput> inputs;
    for (const ClipInput& c : clips) inputs.push_back({c.video, c.tracks, c.transcript});
    auto impl = std::make_unique<Evaluation::Impl>();
    impl->report = vox::pipeline::EvaluateModelOnVideos(m, inputs, o);
    return Evaluation(std::move(impl));
  });
}

}  // namespace voxface
