// Training clips' audio copies and variance floors (clip_audio.h).
#include "pipeline/clip_audio.h"

#include <algorithm>
#include <cstdint>
#include <memory>

#include "audio/memory_source.h"
#include "augment/perturbation.h"
#include "core/error.h"
#include "features/frame_sink.h"
#include "features/phonetic_stream.h"
#include "phonetic/phone_posteriors.h"

namespace vox::pipeline {
namespace {

// FNV-1a of the clip's path: the perturbations' seed, so a clip's noise and room are the same
// wherever it sits in the list.
std::uint64_t ClipSeed(const std::string& name) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
  return h;
}

Eigen::ArrayXd ColumnStddev(const Eigen::MatrixXd& x) {  // x mean-removed
  return (x.array().square().colwise().sum() / static_cast<double>(std::max<Eigen::Index>(1, x.rows())))
      .sqrt()
      .transpose();
}

}  // namespace

void AddAudioCopies(const std::vector<float>& samples, int rate, const std::string& name,
                    const ClipDataOptions& options, const features::FeaturePipelineOptions& fo, ClipData* clip) {
  const std::vector<augment::Copy> copies = augment::ParseRecipe(options.augment);
  for (std::size_t i = 0; i < copies.size(); ++i) {
    const std::string recipe = augment::RecipeText({copies[i]});
    WithContext("audio copy " + recipe, [&] {
      const std::vector<float> y = augment::ApplyCopy(copies[i], samples, rate, ClipSeed(name) + i);
      std::unique_ptr<audio::AudioSource> copy = audio::OpenSamples(y.data(), y.size(), rate, 1, name, {});
      features::FeatureTable table;
      features::ExtractFeatures(*copy, fo, &table);
      if (table.values.rows() < 1) Fail("no audio frames");
      features::AppendPhonetic(y, rate, fo, name, &table);
      clip->audio_copies.push_back(features::FitRows(table.values, clip->frames()));
      clip->audio_copy_names.push_back(recipe);
    });
  }
}

bool FloorsPending(const features::FeaturePipelineOptions& o) {
  return o.normalize && o.normalization.variance && o.normalization.stddev_floor.empty();
}

void ScaleClips(std::vector<ClipData>* clips) {
  if (clips->empty()) return;
  // The acoustic columns only: the phonetic stream (appended last) is log posteriors, already in
  // units that do not depend on the voice or the channel.
  const std::vector<std::string>& columns = clips->front().feature_columns;
  const auto d = static_cast<Eigen::Index>(phonetic::AcousticColumns(columns));
  Eigen::MatrixXd sds(static_cast<Eigen::Index>(clips->size()), d);
  for (std::size_t i = 0; i < clips->size(); ++i)
    sds.row(static_cast<Eigen::Index>(i)) = ColumnStddev((*clips)[i].features.leftCols(d)).transpose();
  Eigen::ArrayXd floor(d);
  for (Eigen::Index c = 0; c < d; ++c) {
    std::vector<double> v(sds.col(c).data(), sds.col(c).data() + sds.rows());
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    floor(c) = kStddevFloorFraction * v[v.size() / 2];
  }
  // The division alone (the clips are already mean-normalised, so the s.d. is the root mean
  // square), by NormalizeColumns's rule (features::StddevDivisor).
  features::NormalizationOptions divide;
  divide.stddev_floor.assign(floor.data(), floor.data() + floor.size());
  auto scale = [&](Eigen::MatrixXd* x) {
    const Eigen::ArrayXd sd = ColumnStddev(*x);
    for (Eigen::Index c = 0; c < d; ++c)
      if (const double by = features::StddevDivisor(divide, static_cast<std::size_t>(c), sd(c)); by > 0)
        x->col(c) /= by;
  };
  for (ClipData& clip : *clips) {
    scale(&clip.features);
    for (Eigen::MatrixXd& copy : clip.audio_copies) scale(&copy);
    clip.stddev_floor = divide.stddev_floor;
  }
}

std::vector<ClipData> WithAudioCopies(const std::vector<ClipData>& clips) {
  std::vector<ClipData> out;
  for (const ClipData& c : clips) {
    ClipData base = c;
    base.audio_copies.clear();
    base.audio_copy_names.clear();
    out.push_back(base);
    for (std::size_t i = 0; i < c.audio_copies.size(); ++i) {
      ClipData copy = base;
      copy.name = c.name + " [" + c.audio_copy_names[i] + "]";
      copy.features = c.audio_copies[i];
      out.push_back(std::move(copy));
    }
  }
  return out;
}

}  // namespace vox::pipeline
