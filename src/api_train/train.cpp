// voxface::Train: TR-98-20 §2 learning (pipeline/train.h) behind the public API, as `voxface
// train` runs it.
#include <memory>
#include <optional>

#include "api/internal.h"
#include "api_cluster/cluster_impl.h"
#include "api_train/train_impl.h"
#include "core/log.h"
#include "pipeline/checkpoint.h"
#include "core/error.h"

namespace voxface {

TrainResult Train(const std::vector<ClipInput>& clips, const TrainOptions& options, const TrainProgress& progress) {
  return Train(clips, options, progress, Cluster::Solo());
}

TrainResult Train(const std::vector<ClipInput>& clips, const TrainOptions& options, const TrainProgress& progress,
                  const Cluster& cluster) {
  const vox::Collective& ranks = *cluster.impl().ranks;
  return detail::Guard([&] {
    options.Validate();
    const vox::pipeline::TrainModelOptions& o = options.impl().options;
    if (clips.empty()) vox::Fail("train: no clips");
    std::vector<vox::pipeline::ClipInput> inputs;
    for (const ClipInput& c : clips) inputs.push_back({c.video, c.tracks});
    // Before tracking anything (hours for a large corpus): enough frames for the states?
    const long frames = vox::pipeline::CountClipFrames(inputs);
    if (frames > 0 && frames < o.hmm.states)
      vox::Fail("--states {} is more than the {} video frames of the {} clip(s); give more video or fewer --states",
                o.hmm.states, frames, inputs.size());

    std::optional<vox::pipeline::TrainCheckpoint> checkpoint;
    if (!o.checkpoint.empty()) checkpoint.emplace(o.checkpoint, inputs, o, ranks);
    std::optional<std::vector<vox::pipeline::ClipData>> saved;
    if (checkpoint) saved = checkpoint->LoadClips();
    if (saved && ranks.root())
      vox::LogInfo("train: {} clips from {} (tracked by an earlier run)", saved->size(), o.checkpoint);
    const std::vector<vox::pipeline::ClipData> data =
        saved ? std::move(*saved)
              : vox::pipeline::LoadClips(
                    inputs, o.clips,
                    [&](size_t i, size_t n, const vox::pipeline::ClipData& c) {
                      if (progress.on_clip)
                        progress.on_clip({static_cast<int>(i), static_cast<int>(n), c.name, c.frames(),
                                          c.confidence.size() ? c.confidence.mean() : 0.0});
                    },
                    ranks);
    if (checkpoint && !saved) checkpoint->SaveClips(data);
    vox::pipeline::TrainedModel trained = vox::pipeline::TrainModel(
        data, o,
        [&](const vox::hmm::IterationRecord& it) {
          if (progress.on_iteration && ranks.root())
            progress.on_iteration({it.iteration, it.z, it.log_posterior, it.log_likelihood, it.states, it.transitions});
        },
        ranks, checkpoint ? &*checkpoint : nullptr);
    TrainSummary s;
    s.clips = static_cast<int>(data.size());
    s.frames = trained.frames;
    s.components = trained.model.face_space.components();
    s.kept_variance = trained.model.face_space.pca().kept_fraction();
    s.states = trained.model.facial.States();
    s.transitions = trained.diagnostics.markov.transitions;
    s.perplexity = trained.diagnostics.markov.perplexity;
    s.entropy_rate_bits = trained.diagnostics.entropy_rate_bits;
    auto impl = std::make_shared<Model::Impl>();
    impl->name = "<trained>";
    impl->model = std::move(trained.model);
    return TrainResult{Model(std::move(impl)), s};
  });
}

}  // namespace voxface
