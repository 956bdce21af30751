#include "controls/controls.h"

#include "controls/block_controls.h"

namespace vox::controls {

std::vector<MouthCue> TimedCues(const std::vector<MouthShape>& shapes, double fps, const MouthCueOptions& options,
                                double duration) {
  if (shapes.empty()) return {};
  std::vector<MouthCue> cues = MakeMouthCues(shapes, fps, options);
  return duration > 0 ? ClipCues(std::move(cues), duration) : cues;
}

Controls ComputeControls(const model::VoxfaceModel& model, const Eigen::MatrixXd& points,
                         const VoiceEvidence& voice, double fps, const ControlOptions& options,
                         double duration, unsigned parts) {
  // The whole as one block (block_controls.h), then the cues over every frame's shape.
  const BlockControls blocks(model, voice, points.rows(), options);
  Controls c = blocks.Block(points, 0, parts);
  if ((parts & kMouth) != 0) c.cues = TimedCues(c.shapes, fps, options.cues, duration);
  return c;
}

}  // namespace vox::controls
