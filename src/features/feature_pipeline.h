// Streaming feature extraction: samples in, one row per output frame out, at the native 10 ms
// analysis rate or at a video frame rate (video_alignment.h). Samples are consumed block by
// block and only a window's worth is buffered, so an hour of audio never sits in memory.
//
//   auto source = audio::OpenAudio(path, {});               // audio/audio_source.h, 16 kHz mono
//   FeaturePipelineOptions options;                         // default set at 25 fps
//   options.fps = Rational::Parse("30000/1001");
//   FeatureTable table;                                     // or CsvFeatureWriter etc.
//   ExtractFeatures(*source, options, &table);              // table.values is T x D
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "audio/audio_source.h"
#include "core/progress.h"
#include "features/deltas.h"
#include "features/feature_set.h"
#include "features/frame_sink.h"
#include "features/video_alignment.h"

namespace vox::features {

struct FeaturePipelineOptions {
  FeatureSetOptions features;
  // false: deliver video frames at `fps`; true: native analysis frames (rastamat framing,
  // time = window centre), as `voxface features --rate analysis`.
  bool analysis_rate = false;
  // 25/1: the GRID corpus and PAL video rate the project trains on.
  Rational fps{25, 1};
  // 0: NumVideoFrames(duration) = ceil(duration * fps); > 0: exactly this many (the video's
  // own frame count, when the caller knows it).
  std::int64_t num_video_frames = 0;
  // false: deltas (d_ columns, rastamat deltas.m on analysis frames) double the dimension;
  // the facial HMM adds its own velocities, so the vocal side opts in.
  bool deltas = false;
  // false: per-utterance normalisation needs the whole utterance before the first row.
  bool normalize = false;
  NormalizationOptions normalization;
  // true: the callers that hold the whole utterance (training clips, animate) append the
  // phonetic stream (phonetic/phone_posteriors.h, its ph_ columns) after these features; the
  // streaming pipeline itself never computes it, and normalisation leaves it alone.
  bool phonetic = false;
  void Validate() const;
  // Out of line (as FeatureSetOptions'), so the one definition is libvoxface's.
  FeaturePipelineOptions();
  FeaturePipelineOptions(const FeaturePipelineOptions&);
  FeaturePipelineOptions(FeaturePipelineOptions&&) noexcept;
  FeaturePipelineOptions& operator=(const FeaturePipelineOptions&);
  FeaturePipelineOptions& operator=(FeaturePipelineOptions&&) noexcept;
  ~FeaturePipelineOptions();
};

class FeaturePipeline {
 public:
  // name: the input's name for error messages.
  FeaturePipeline(const FeaturePipelineOptions& options, int sample_rate, std::string name);
  ~FeaturePipeline();

  // Output column names: the feature set's, then "d_" + each when deltas are on.
  const std::vector<std::string>& column_names() const { return columns_; }
  // Feeds samples in [-1, 1]; finished rows go to sink->Row (sink->Begin on the first call).
  void Push(const float* samples, std::size_t count, FrameSink* sink);
  // Ends the stream, emits the remaining rows and calls sink->End(). Throws vox::Error naming
  // the input if it was shorter than one analysis window.
  void Finish(FrameSink* sink);

 private:
  void ComputeReadyFrames(std::int64_t available, FrameSink* sink);
  void EmitAnalysisRow(const double* row, FrameSink* sink);
  void Output(std::int64_t k, const double* row, FrameSink* sink);

  FeaturePipelineOptions options_;
  std::string name_;
  FeatureSet set_;
  std::unique_ptr<FeatureSet::Scratch> scratch_;
  std::unique_ptr<FeatureSet::State> state_;
  std::unique_ptr<DeltaStream> deltas_;
  std::unique_ptr<VideoFrameAligner> aligner_;
  std::vector<std::string> columns_;
  std::vector<float> buffer_;        // samples from absolute index buffer_start_
  std::int64_t buffer_start_ = 0;    // negative at first: zero padding for centred windows
  std::int64_t total_ = 0;           // samples pushed
  std::int64_t next_frame_ = 0;      // next analysis frame to compute
  std::int64_t emitted_analysis_ = 0;
  int lead_ = 0, reach_ = 0;         // frame k needs samples [k hop - lead, k hop + reach)
  bool begun_ = false;
  std::vector<double> row_, frame_, delta_, combined_;
};

// Reads `source` to the end in blocks through a FeaturePipeline into `sink` (wrapped in a
// NormalizingSink when options.normalize). `progress` hears kExtractStage in seconds of audio
// read (of its length, when the source knows it).
void ExtractFeatures(audio::AudioSource& source, const FeaturePipelineOptions& options, FrameSink* sink,
                     const ProgressReporter& progress = {});
inline constexpr std::string_view kExtractStage = "analysing";

}  // namespace vox::features
