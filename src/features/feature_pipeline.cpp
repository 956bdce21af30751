#include "features/feature_pipeline.h"

#include <algorithm>

#include "core/error.h"

namespace vox::features {

FeaturePipelineOptions::FeaturePipelineOptions() = default;
FeaturePipelineOptions::FeaturePipelineOptions(const FeaturePipelineOptions&) = default;
FeaturePipelineOptions::FeaturePipelineOptions(FeaturePipelineOptions&&) noexcept = default;
FeaturePipelineOptions& FeaturePipelineOptions::operator=(const FeaturePipelineOptions&) = default;
FeaturePipelineOptions& FeaturePipelineOptions::operator=(FeaturePipelineOptions&&) noexcept = default;
FeaturePipelineOptions::~FeaturePipelineOptions() = default;

void FeaturePipelineOptions::Validate() const {
  features.Validate();
  if (!analysis_rate && !fps.IsFrameRate())
    FailOption("feature options: frame rate {} is outside (0, 1000] (or its terms exceed 2^31 - 1)", fps.ToString());
  if (num_video_frames < 0) FailOption("feature options: negative video frame count");
}

FeaturePipeline::FeaturePipeline(const FeaturePipelineOptions& options, int sample_rate,
                                 std::string name)
    : options_((options.Validate(), options)),
      name_(std::move(name)),
      set_(options.features, sample_rate),
      scratch_(set_.MakeScratch()),
      state_(set_.MakeState()) {
  const FrameLayout& layout = set_.layout();
  columns_ = set_.column_names();
  const int dim = set_.dim();
  if (options_.deltas) {
    deltas_ = std::make_unique<DeltaStream>(dim);
    for (int j = 0; j < dim; ++j) columns_.push_back("d_" + columns_[j]);
  }
  const int pitch = set_.pitch_window();
  const std::int64_t pitch_start = layout.CentredStart(0, pitch);
  lead_ = pitch > 0 ? static_cast<int>(std::max<std::int64_t>(0, -pitch_start)) : 0;
  reach_ = pitch > 0 ? static_cast<int>(std::max<std::int64_t>(layout.window, pitch_start + pitch))
                     : layout.window;
  buffer_.assign(lead_, 0.0f);  // samples before the start are silence
  buffer_start_ = -lead_;
  if (!options_.analysis_rate) {
    const int gated = set_.f0_column();
    aligner_ = std::make_unique<VideoFrameAligner>(
        layout, options_.fps, static_cast<int>(columns_.size()), gated,
        options_.num_video_frames > 0 ? options_.num_video_frames : -1);
  }
  row_.assign(dim, 0.0);
  frame_.assign(dim, 0.0);
  delta_.assign(dim, 0.0);
  combined_.assign(columns_.size(), 0.0);
}

FeaturePipeline::~FeaturePipeline() = default;

void FeaturePipeline::Output(std::int64_t k, const double* row, FrameSink* sink) {
  if (aligner_) {
    aligner_->Push(row, [&](std::int64_t t, double time, const double* v) { sink->Row(t, time, v); });
  } else {
    sink->Row(k, set_.layout().CentreTime(k), row);
  }
}

void FeaturePipeline::EmitAnalysisRow(const double* row, FrameSink* sink) {
  const int dim = set_.dim();
  if (!deltas_) {
    Output(emitted_analysis_++, row, sink);
    return;
  }
  if (deltas_->Push(row, frame_.data(), delta_.data())) {
    std::copy(frame_.begin(), frame_.end(), combined_.begin());
    std::copy(delta_.begin(), delta_.end(), combined_.begin() + dim);
    Output(emitted_analysis_++, combined_.data(), sink);
  }
}

void FeaturePipeline::ComputeReadyFrames(std::int64_t available, FrameSink* sink) {
  const FrameLayout& layout = set_.layout();
  const int pitch = set_.pitch_window();
  while (next_frame_ * layout.hop + reach_ <= available) {
    const std::int64_t start = next_frame_ * layout.hop;
    const float* frame = &buffer_[static_cast<std::size_t>(start - buffer_start_)];
    const float* pitch_frame =
        pitch > 0 ? &buffer_[static_cast<std::size_t>(layout.CentredStart(next_frame_, pitch) -
                                                      buffer_start_)]
                  : nullptr;
    set_.Compute(frame, pitch_frame, state_.get(), row_.data(), scratch_.get());
    ++next_frame_;
    EmitAnalysisRow(row_.data(), sink);
  }
  // Drop samples no later frame needs, in large steps so the copy is amortised.
  const std::int64_t keep_from = next_frame_ * layout.hop - lead_;
  if (keep_from - buffer_start_ > 1 << 16) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + (keep_from - buffer_start_));
    buffer_start_ = keep_from;
  }
}

void FeaturePipeline::Push(const float* samples, std::size_t count, FrameSink* sink) {
  if (!begun_) {
    sink->Begin(columns_);
    begun_ = true;
  }
  buffer_.insert(buffer_.end(), samples, samples + count);
  total_ += static_cast<std::int64_t>(count);
  ComputeReadyFrames(total_, sink);
}

void FeaturePipeline::Finish(FrameSink* sink) {
  if (!begun_) {
    sink->Begin(columns_);
    begun_ = true;
  }
  const FrameLayout& layout = set_.layout();
  const std::int64_t frames = layout.NumFrames(total_);
  if (frames == 0)
    Fail("{}: audio is {} samples long, shorter than one {}-sample analysis window", name_,
         total_, layout.window);
  // Frames that fit the signal but whose pitch window runs past its end see silence there.
  const std::int64_t needed = (frames - 1) * layout.hop + reach_;
  if (needed > total_) buffer_.resize(buffer_.size() + (needed - total_), 0.0f);
  ComputeReadyFrames(std::max(needed, total_), sink);
  VOX_ASSERT(next_frame_ >= frames);
  if (deltas_) {
    const int dim = set_.dim();
    while (deltas_->Flush(frame_.data(), delta_.data())) {
      std::copy(frame_.begin(), frame_.end(), combined_.begin());
      std::copy(delta_.begin(), delta_.end(), combined_.begin() + dim);
      Output(emitted_analysis_++, combined_.data(), sink);
    }
  }
  if (aligner_)
    aligner_->Finish(NumVideoFrames(total_, layout.sample_rate, options_.fps),
                     [&](std::int64_t t, double time, const double* v) { sink->Row(t, time, v); });
  sink->End();
}

void ExtractFeatures(audio::AudioSource& source, const FeaturePipelineOptions& options, FrameSink* sink,
                     const ProgressReporter& progress) {
  std::unique_ptr<NormalizingSink> normalizing;
  if (options.normalize) {
    normalizing = std::make_unique<NormalizingSink>(options.normalization, sink);
    sink = normalizing.get();
  }
  FeaturePipeline pipeline(options, source.sample_rate(), source.name());
  std::vector<float> block(1 << 14);  // 1 s at 16 kHz: few calls, small buffer
  const int rate = source.sample_rate();
  const int64_t length = source.length();
  const int64_t total = length > 0 ? (length + rate - 1) / rate : 0;  // whole seconds, rounded up
  int64_t read = 0;
  progress.Report(kExtractStage, "s", 0, total);
  while (const std::size_t n = source.Read(block.data(), block.size())) {
    pipeline.Push(block.data(), n, sink);
    read += static_cast<int64_t>(n);
    progress.Report(kExtractStage, "s", read / rate, total);
  }
  pipeline.Finish(sink);
  progress.Report(kExtractStage, "s", (read + rate - 1) / rate, (read + rate - 1) / rate);
}

}  // namespace vox::features
