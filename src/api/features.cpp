// voxface::ExtractFeatures / WriteFeatures: the audio stage's feature pipeline (audio/
// feature_pipeline.h) behind the public options, as `voxface features` runs it.
#include "voxface/features.hpp"

#include "api/internal.h"
#include "audio/audio_source.h"
#include "features/feature_pipeline.h"
#include "features/feature_writer.h"
#include "features/frame_sink.h"
#include "core/atomic_file.h"

namespace voxface {
namespace {

std::string GroupList(const std::vector<vox::features::FeatureGroup>& groups) {
  std::string list;
  for (vox::features::FeatureGroup g : groups) {
    if (!list.empty()) list += ',';
    list += vox::features::FeatureGroupName(g);
  }
  return list;
}

vox::features::FeaturePipelineOptions Internal(const FeatureOptions& o) {
  vox::features::FeaturePipelineOptions p;
  if (!o.groups.empty()) p.features.groups = vox::features::ParseFeatureGroups(o.groups);
  if (o.lpc_order != 0) p.features.lpc.order = o.lpc_order;
  p.analysis_rate = o.analysis_rate;
  if (!o.analysis_rate) p.fps = vox::Rational{o.fps.num, o.fps.den};
  p.num_video_frames = o.frames;
  p.deltas = o.deltas;
  p.normalize = o.normalize;
  p.features.noise.enabled = o.denoise;
  p.Validate();
  return p;
}

std::unique_ptr<vox::audio::AudioSource> Open(const std::string& path, const FeatureOptions& o) {
  vox::audio::OpenAudioOptions open;
  if (o.sample_rate != 0) open.target_rate = o.sample_rate;
  return vox::audio::OpenAudio(path, open);
}

}  // namespace

void CheckFeatureOptions(const FeatureOptions& options) {
  detail::Guard([&] {
    Internal(options);
    vox::audio::OpenAudioOptions open;
    if (options.sample_rate != 0) open.target_rate = options.sample_rate;
    open.Validate();
  });
}

FeatureOptions DefaultFeatureOptions() {
  const vox::features::FeaturePipelineOptions p;
  FeatureOptions o;
  o.groups = GroupList(p.features.groups);
  o.fps = {p.fps.num, p.fps.den};
  o.lpc_order = p.features.lpc.order;
  o.sample_rate = vox::audio::OpenAudioOptions{}.target_rate;
  return o;
}

FrameRate ParseFrameRate(const std::string& text) {
  return detail::Guard([&] {
    const vox::Rational r = vox::Rational::Parse(text);
    return FrameRate{r.num, r.den};
  });
}

FeatureTable ExtractFeatures(const std::string& path, const FeatureOptions& options) {
  return detail::Guard([&] {
    const vox::features::FeaturePipelineOptions p = Internal(options);
    auto source = Open(path, options);
    vox::features::FeatureTable table;
    vox::features::ExtractFeatures(*source, p, &table);
    FeatureTable out;
    out.columns = std::move(table.columns);
    out.times = std::move(table.times);
    out.values.resize(static_cast<std::size_t>(table.values.size()));
    for (Eigen::Index r = 0; r < table.values.rows(); ++r)
      for (Eigen::Index c = 0; c < table.values.cols(); ++c)
        out.values[static_cast<std::size_t>(r * table.values.cols() + c)] = table.values(r, c);
    return out;
  });
}

void WriteFeatures(const std::string& path, const std::string& output, const FeatureOptions& options) {
  WriteFeatures(path, output, options, {});
}

void WriteFeatures(const std::string& path, const std::string& output, const FeatureOptions& options,
                   const ProgressCallback& progress) {
  detail::Guard([&] {
    const vox::features::FeaturePipelineOptions p = Internal(options);
    // The format from the name before any work, so a typo costs nothing.
    const vox::features::FeatureFormat format = vox::features::FeatureFormatForPath(output);
    auto source = Open(path, options);
    vox::AtomicFile file(output);
    vox::features::FeatureWriter writer(&file.stream(), format, p.analysis_rate ? "analysis" : p.fps.ToString(),
                                     source->sample_rate());
    vox::features::ExtractFeatures(*source, p, &writer, detail::Reporter(progress));
    file.Commit();
  });
}

}  // namespace voxface
