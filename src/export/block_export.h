// A motion written to its outputs as runtime::Animator::RunBlocks makes it (issue 24: an hour of
// offline `animate` is never held whole, so its memory is flat in the input's length): every
// output's FrameWriter (format.h) is given each block in turn, with the block's controls computed
// once for all of them (controls::BlockControls: the voicing of every frame from the audio's
// evidence first), every frame's mouth shape kept for the cues, which are timed at the end; each
// file is written whole or not at all (vox::AtomicFile, committed by End).
//
//   exporting::BlockExport out(model, {{format, "x.json", request}});
//   animator.RunBlocks(*source, out);
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "controls/block_controls.h"
#include "core/atomic_file.h"
#include "export/format.h"
#include "runtime/animate.h"
#include "runtime/motion_decoder.h"

namespace vox::exporting {

// The controls of a motion as the formats read them: the voicing's evidence is its energy and
// periodicity, digital silence its silence energy, and the cues end with the audio.
controls::ControlOptions MotionControlOptions(const runtime::Animation& motion);
controls::VoiceEvidence MotionVoice(const runtime::Animation& motion);
double MotionDuration(const runtime::Animation& motion);  // seconds; 0 when unknown

struct BlockOutput {
  std::shared_ptr<const Format> format;  // blockwise()
  std::filesystem::path path;
  // Its model, audio path, settings and progress (animation and controls are BlockExport's).
  ExportRequest request;
};

class BlockExport final : public runtime::AnimationSink {
 public:
  // `model` (not owned) must outlive this: the controls' calibration. Throws vox::Error for a
  // format that cannot be written block by block.
  BlockExport(const model::VoxfaceModel& model, std::vector<BlockOutput> outputs);
  void Begin(const runtime::Animation& head, std::int64_t frames) override;
  void Block(const runtime::MotionBlock& block) override;
  void End() override;

 private:
  const model::VoxfaceModel& model_;
  std::vector<BlockOutput> outputs_;
  unsigned parts_ = 0;  // the controls any output reads
  runtime::Animation head_, block_;
  std::optional<controls::BlockControls> controls_;
  controls::Controls block_controls_, end_controls_;
  std::vector<std::unique_ptr<AtomicFile>> files_;
  std::vector<std::unique_ptr<FrameWriter>> writers_;
};

}  // namespace vox::exporting
