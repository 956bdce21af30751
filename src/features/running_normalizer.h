// Per-utterance normalisation's running form (issue 22 point 1, for live input, issue 24): each
// row is normalised by the mean and s.d. of the rows so far, so it leaves at once instead of
// waiting for the utterance's end. Equal weights over the first `memory_frames` rows (the
// utterance form, exactly, on an input that short), then exponential forgetting with that time
// constant, so a change of microphone or level is absorbed within a few memories.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "features/frame_sink.h"

namespace vox::features {

struct RunningNormalizationOptions {
  // What to remove and the s.d. floors, as NormalizingSink's.
  NormalizationOptions normalization;
  // 125 frames, 5 s at 25 fps: a few sentences, so a phone's colour averages out while a new
  // room or level is forgotten within ~15 s; the utterance form is the limit of a long memory.
  int memory_frames = 125;
  void Validate() const;  // throws vox::Error
};

class RunningNormalizingSink : public FrameSink {
 public:
  RunningNormalizingSink(const RunningNormalizationOptions& options, FrameSink* downstream);
  void Begin(const std::vector<std::string>& columns) override;
  void Row(std::int64_t index, double time, const double* values) override;
  void End() override { downstream_->End(); }

 private:
  RunningNormalizationOptions options_;
  FrameSink* downstream_;
  std::int64_t seen_ = 0;
  Eigen::ArrayXd mean_, var_;
  Eigen::RowVectorXd out_;
};

}  // namespace vox::features
