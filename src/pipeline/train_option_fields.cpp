#include "pipeline/train_option_fields.h"

#include <string>
#include <type_traits>

#include "hmm/baum_welch.h"
#include "synth/vocal_hmm.h"
#include "track/lip_channel.h"

namespace vox::pipeline {
namespace {

// A plain field: `ref` maps the options to the member (nested members included).
template <typename Ref>
TrainOptionField Plain(const char* key, Ref ref, std::optional<nlohmann::json> legacy = std::nullopt) {
  using T = std::decay_t<decltype(ref(std::declval<TrainModelOptions&>()))>;
  return {key, [ref](const TrainModelOptions& o) { return nlohmann::json(ref(o)); },
          [ref](const nlohmann::json& j, TrainModelOptions& o) { ref(o) = j.get<T>(); }, std::move(legacy)};
}

// An enumerated field, stored by name.
template <typename Ref, typename Name, typename Parse>
TrainOptionField Named(const char* key, Ref ref, Name name, Parse parse,
                       std::optional<nlohmann::json> legacy = std::nullopt) {
  return {key, [ref, name](const TrainModelOptions& o) { return nlohmann::json(name(ref(o))); },
          [ref, parse](const nlohmann::json& j, TrainModelOptions& o) { ref(o) = parse(j.get<std::string>()); },
          std::move(legacy)};
}

// Generic, so one accessor reads a const options struct and writes a mutable one.
#define VOX_FIELD(member) [](auto& o) -> auto& { return o.member; }

std::vector<TrainOptionField> MakeFields() {
  const TrainModelOptions d;  // defaults, for the keys older models lack
  return {
      Plain("states", VOX_FIELD(hmm.states)),
      Named("estimator", VOX_FIELD(hmm.estimator), hmm::EstimatorName, hmm::ParseEstimator),
      Plain("seed", VOX_FIELD(hmm.seed)),
      Plain("max_iterations", VOX_FIELD(hmm.max_iterations)),
      Plain("tolerance", VOX_FIELD(hmm.tolerance)),
      Plain("z_start", VOX_FIELD(hmm.z.z_start)),
      Plain("z_final", VOX_FIELD(hmm.z.z_final)),
      Plain("anneal_iterations", VOX_FIELD(hmm.z.anneal_iterations)),
      Plain("trimming", VOX_FIELD(hmm.trimming)),
      Plain("trim_interval", VOX_FIELD(hmm.trim_interval)),
      Plain("covariance_prior", VOX_FIELD(hmm.covariance_prior)),
      Plain("variance_floor", VOX_FIELD(hmm.variance_floor)),
      Named("remap", VOX_FIELD(remap.mode), synth::RemapModeName, synth::ParseRemapMode),
      Plain("remap_variance_floor", VOX_FIELD(remap.variance_floor)),
      Plain("pca_variance", VOX_FIELD(pca.variance_fraction)),
      Plain("pca_max_components", VOX_FIELD(pca.max_components)),
      // Models from before the tracker choice were all tracked by the mesh.
      Plain("tracker", VOX_FIELD(clips.track.tracker), "mesh"),
      Plain("track_passes", VOX_FIELD(clips.track.track.passes)),
      // Models from before the lip channel tracked the mesh's lips in grey.
      Named("track_lip_channel", VOX_FIELD(clips.track.track.lip_channel), track::LipChannelName,
            track::ParseLipChannel, "gray"),
      Plain("track_smooth", VOX_FIELD(clips.track.smooth), true),
      Plain("landmark_subpixel", VOX_FIELD(clips.track.landmarks.subpixel), d.clips.track.landmarks.subpixel),
      Plain("hybrid_prior_sd_iod", VOX_FIELD(clips.track.hybrid.prior_sd_iod), d.clips.track.hybrid.prior_sd_iod),
      Plain("max_frame_mismatch", VOX_FIELD(clips.max_frame_mismatch)),
  };
}

#undef VOX_FIELD

}  // namespace

const std::vector<TrainOptionField>& TrainOptionFields() {
  static const std::vector<TrainOptionField> fields = MakeFields();
  return fields;
}

}  // namespace vox::pipeline
