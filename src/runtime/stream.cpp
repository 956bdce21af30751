#include "runtime/stream.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/log.h"
#include "features/video_alignment.h"
#include "runtime/voice_adaptation.h"
#include "runtime/warp.h"

namespace vox::runtime {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Counts the rows a pipeline delivers.
struct RowCounter final : features::FrameSink {
  std::int64_t rows = 0;
  void Begin(const std::vector<std::string>&) override {}
  void Row(std::int64_t, double, const double*) override { ++rows; }
  void End() override {}
};

// The steady-state look-ahead of `push` (silence in, rows out), 1 ms at a time: frames 4-15
// are past the start's padding, and the largest lead among them is the pipeline's.
template <typename Push>
double MeasureLookahead(int rate, Rational fps, Push push) {
  const int step = std::max(1, rate / 1000);
  const std::vector<float> zeros(static_cast<std::size_t>(step), 0.0f);
  std::int64_t fed = 0, rows = 0;
  double lead = 0;
  const std::int64_t limit = 10LL * rate;
  while (rows < 16 && fed < limit) {
    const std::int64_t now = push(zeros.data(), zeros.size());
    fed += step;
    for (; rows < now; ++rows)
      if (rows >= 4)
        lead = std::max(lead, static_cast<double>(fed) / rate - static_cast<double>(rows) * fps.den / fps.num);
  }
  return lead;
}

}  // namespace

void StreamOptions::Validate() const {
  if (lag < 0 || lag > 100'000) FailOption("live: the lag must be 0-100000 frames, got {}", lag);
  if (block < 1 || block > 100'000) FailOption("live: the block must be 1-100000 frames, got {}", block);
}

double FeatureLookahead(const features::FeaturePipelineOptions& options, int sample_rate,
                        const std::optional<Warp>& warp) {
  features::FeaturePipelineOptions fo = options;
  std::optional<audio::Resampler> resampler;
  if (warp) {
    resampler.emplace(warp->rate, warp->resampled_rate);
    fo.fps = warp->Fps(options.fps);  // rows still stand for the input's frames, at options.fps
  }
  features::FeaturePipeline pipeline(fo, sample_rate, "<look-ahead>");
  RowCounter counter;
  std::vector<float> out;
  return MeasureLookahead(sample_rate, options.fps, [&](const float* s, std::size_t n) {
    if (resampler) {
      out.clear();
      resampler->Process(s, n, out);
      pipeline.Push(out.data(), out.size(), &counter);
    } else {
      pipeline.Push(s, n, &counter);
    }
    return counter.rows;
  });
}

Animator StreamingAnimator(const model::VoxfaceModel& model, AnimateOptions options) {
  if (options.adapt)
    FailOption("live: --adapt listens to the input's first minute before animating it; adapt the model to the "
               "voice first (voxface adapt) and stream with the adapted model");
  options.running_normalization = true;
  options.phonetic = false;
  if (!options.transcript.empty()) {
    LogInfo("live: a transcript aligns a whole utterance; a stream does not use it");
    options.transcript.clear();
  }
  return Animator(model, options);
}

// The pipeline's rows: a tap of the raw energy in front of the running normalisation, then the
// stream's own sink behind it.
class AnimationStream::Sink final : public features::FrameSink {
 public:
  Sink(AnimationStream* stream, features::FrameSink* downstream) : stream_(stream), downstream_(downstream) {}
  void Begin(const std::vector<std::string>& columns) override {
    if (downstream_) {
      const auto it = std::find(columns.begin(), columns.end(), "energy");
      tap_ = it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
      downstream_->Begin(columns);
      return;
    }
    const model::VoxfaceModel& m = stream_->animator_.model_;
    if (columns != m.feature_columns)
      Fail("{}: the feature pipeline gives {} columns, the model was trained on {} other ones", stream_->options_.name, columns.size(),
           m.feature_columns.size());
  }
  void Row(std::int64_t index, double time, const double* values) override {
    if (downstream_) {
      raw_ = tap_ >= 0 ? values[tap_] : kNaN;
      downstream_->Row(index, time, values);
      return;
    }
    stream_->OnFeatures(index, values, upstream_ ? upstream_->raw_ : kNaN);
  }
  void End() override {
    if (downstream_) downstream_->End();
  }
  Sink* upstream_ = nullptr;  // the tap, for the final sink

 private:
  AnimationStream* stream_;
  features::FrameSink* downstream_;  // null: the final sink
  int tap_ = -1;
  double raw_ = kNaN;
};

AnimationStream::AnimationStream(const Animator& animator, StreamOptions options, StreamCallback on_frame)
    : animator_(animator),
      options_((options.Validate(), options)),
      on_frame_(std::move(on_frame)),
      features_(animator.features_),
      decoder_(animator, {options.lag, options.block}, options.name, [this](const MotionBlock& b) { Deliver(b); }) {
  const model::VoxfaceModel& m = animator_.model_;
  if (features_.phonetic)
    Fail("live: the animator uses the phonetic stream, which needs the whole utterance (StreamingAnimator)");
  if (!animator_.options_.running_normalization && features_.normalize)
    Fail("live: the animator normalises by the whole utterance (StreamingAnimator)");
  const int rate = animator_.open_options().target_rate;
  const double alpha = animator_.options_.warp != 1.0 ? animator_.options_.warp : StoredWarp(m);
  std::optional<Warp> warp;
  if (alpha != 1.0 && !Warp::Of(alpha, rate).none()) warp = Warp::Of(alpha, rate);
  features::FeaturePipelineOptions fo = features_;
  fo.normalize = false;  // the running form below, not the utterance's
  // What the front end holds back, warp included: measured on a throwaway copy of it.
  features_lookahead_ = FeatureLookahead(fo, rate, warp);
  if (warp) {
    warp_.emplace(warp->rate, warp->resampled_rate);
    features_.fps = fo.fps = warp->Fps(features_.fps);
  }
  const auto col = std::find(m.feature_columns.begin(), m.feature_columns.end(), "energy");
  energy_column_ = col == m.feature_columns.end() ? -1 : static_cast<int>(col - m.feature_columns.begin());
  sink_ = std::make_unique<Sink>(this, nullptr);
  if (features_.normalize) {
    features::RunningNormalizationOptions r;
    r.normalization = features_.normalization;
    r.memory_frames = std::max(1, static_cast<int>(std::lround(kRunningMemorySeconds * m.fps())));
    normalizer_ = std::make_unique<features::RunningNormalizingSink>(r, sink_.get());
    tap_ = std::make_unique<Sink>(this, normalizer_.get());
    sink_->upstream_ = tap_.get();
  }
  pipeline_ = std::make_unique<features::FeaturePipeline>(fo, rate, options_.name);
  if (energy_column_ >= 0) periodicity_.emplace(rate, features_.fps);
}

AnimationStream::~AnimationStream() = default;

double AnimationStream::lookahead_seconds() const {
  const Rational fps = animator_.model_.frame_rate;
  return features_lookahead_ + static_cast<double>(options_.lag) * fps.den / fps.num;
}

void AnimationStream::Feed(const float* samples, std::size_t count) {
  if (count == 0) return;
  if (periodicity_) periodicity_->Push(samples, count);
  pipeline_->Push(samples, count, tap_ ? static_cast<features::FrameSink*>(tap_.get()) : sink_.get());
}

void AnimationStream::Push(const float* samples, std::size_t count) {
  if (finished_) Fail("{}: Push after Finish", options_.name);
  if (count > 0 && samples == nullptr) Fail("{}: no sample buffer", options_.name);
  for (std::size_t i = 0; i < count; ++i)
    if (!std::isfinite(samples[i])) Fail("{}: sample {} is not finite", options_.name, samples_ + static_cast<std::int64_t>(i));
  samples_ += static_cast<std::int64_t>(count);
  if (warp_) {
    warped_.clear();
    warp_->Process(samples, count, warped_);
    Feed(warped_.data(), warped_.size());
  } else {
    Feed(samples, count);
  }
}

void AnimationStream::OnFeatures(std::int64_t index, const double* values, double raw_energy) {
  if (want_rows_ >= 0 && index >= want_rows_) return;  // the warp's rounding: one row past the input
  const model::VoxfaceModel& m = animator_.model_;
  const auto d = static_cast<Eigen::Index>(m.feature_columns.size());
  row_ = Eigen::Map<const Eigen::RowVectorXd>(values, d);
  if (animator_.stored_transform_) ApplyTransform(*animator_.stored_transform_, &row_);
  if (!row_.allFinite()) Fail("{}: frame {}: features hold NaN or Inf", options_.name, index);
  animator_.emissions_.LogLikelihoods(row_, log_b_, scratch_);
  const double energy = !features_.normalize && energy_column_ >= 0 ? values[energy_column_] : raw_energy;
  energies_.push_back(energy);
  last_row_.assign(values, values + d);
  last_energy_ = raw_energy;
  ++rows_;
  const Eigen::RowVectorXd lb = log_b_.row(0);
  decoder_.Push(lb.data());
}

void AnimationStream::Deliver(const MotionBlock& b) {
  const model::VoxfaceModel& m = animator_.model_;
  for (Eigen::Index k = 0; k < b.size(); ++k) {
    const std::int64_t t = b.first + k;
    frame_.index = t;
    frame_.time = static_cast<double>(t) * m.frame_rate.den / m.frame_rate.num;
    frame_.state = b.states[static_cast<std::size_t>(k)];
    frame_.confidence = b.confidence(k);
    frame_.coefficients = b.coefficients.row(k);
    frame_.points = b.points.row(k);
    frame_.energy.assign(energies_.begin() + k, energies_.end());
    frame_.periodicity.assign(frame_.energy.size(), kNaN);
    if (periodicity_) {
      frame_.periodicity[0] = periodicity_->Take(t);
      for (std::size_t j = 1; j < frame_.periodicity.size(); ++j)
        frame_.periodicity[j] = periodicity_->Peek(t + static_cast<std::int64_t>(j));
    }
    ++delivered_;
    if (on_frame_) on_frame_(frame_);
  }
  energies_.erase(energies_.begin(), energies_.begin() + b.size());
}

void AnimationStream::Finish() {
  if (finished_) Fail("{}: Finish called twice", options_.name);
  finished_ = true;
  const model::VoxfaceModel& m = animator_.model_;
  const int rate = animator_.open_options().target_rate;
  const std::int64_t one_frame = (static_cast<std::int64_t>(rate) * m.frame_rate.den + m.frame_rate.num - 1) /
                                 m.frame_rate.num;
  if (samples_ < one_frame)
    Fail("{}: audio is {:.3f} s long, shorter than one frame ({:.3f} s at {} fps)", options_.name,
         static_cast<double>(samples_) / rate, static_cast<double>(m.frame_rate.den) / m.frame_rate.num, m.fps());
  if (warp_) {
    // The warped signal's frames are fitted to the input's count (Animator::Extract's FitRows).
    want_rows_ = features::NumVideoFrames(samples_, rate, m.frame_rate);
    warped_.clear();
    warp_->Flush(warped_);
    Feed(warped_.data(), warped_.size());
  }
  pipeline_->Finish(tap_ ? static_cast<features::FrameSink*>(tap_.get()) : sink_.get());
  if (warp_)
    while (rows_ < want_rows_ && !last_row_.empty()) {
      const std::vector<double> repeat = last_row_;
      OnFeatures(rows_, repeat.data(), last_energy_);
    }
  decoder_.Finish();
}

}  // namespace vox::runtime
