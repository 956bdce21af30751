// The pictures of an animation video (animate_video.h), one per synthesised frame: the warped
// reference photo, or the 3D head. Both start from the model's reference image, padded to even
// sizes for yuv420p (the extra row / column repeats the edge and moves no point).
#pragma once

#include <memory>

#include <opencv2/core.hpp>

#include "model/voxface_model.h"
#include "preview/animate_video.h"
#include "runtime/animate.h"

namespace vox::preview {

class FrameRenderer {
 public:
  virtual ~FrameRenderer() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  // Frame t (0 <= t < animation.frames()); valid until the next call.
  virtual const cv::Mat& Render(int t) = 0;
};

// Throws vox::Error naming `path` when the model has no reference image, it does not decode, or
// (3D) the head cannot be fitted to the model's points.
std::unique_ptr<FrameRenderer> MakeFrameRenderer(const model::VoxfaceModel& model, const runtime::Animation& animation,
                                                 const VideoView& view, const std::string& path);

}  // namespace vox::preview
