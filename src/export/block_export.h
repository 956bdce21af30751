// A motion written to its outputs as runtime::Animator::RunBlocks makes it (issue 24: an hour of
// offline `animate` is never held whole, so its memory is flat in the input's length): every
// output's FrameWriter (format.h) is given each block in turn, with the block's controls computed
// once for all of them (controls::BlockControls: the voicing of every frame from the audio's
// evidence first), every frame's mouth shape kept for the cues, which are timed at the end; each
// file is written whole or not at all (vox::AtomicFile, committed by End). The controls and the
// writers run on a thread of their own, up to two blocks behind the decoder: turning an hour's
// motion into its controls and 300 MB of JSON is a third of the run, and on a second core the
// decoder need not wait for it. The bytes do not depend on it (one thread writes each file, in
// order).
//
//   exporting::BlockExport out(model, {{format, "x.json", request}});
//   animator.RunBlocks(*source, out);
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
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
  ~BlockExport() override;  // stops the writers' thread; uncommitted files are removed
  BlockExport(const BlockExport&) = delete;
  BlockExport& operator=(const BlockExport&) = delete;
  void Begin(const runtime::Animation& head, std::int64_t frames) override;
  // Rethrows, on the caller's thread, what a writer threw on its own.
  void Block(const runtime::MotionBlock& block) override;
  void End() override;

 private:
  // A block with its controls, queued for the writers.
  struct Pending {
    runtime::Animation block;
    controls::Controls controls;
    std::int64_t first = 0;
  };
  void Write();  // the writers' thread
  void Stop();   // waits for it; what it threw is kept in error_
  void Rethrow();

  const model::VoxfaceModel& model_;
  std::vector<BlockOutput> outputs_;
  unsigned parts_ = 0;  // the controls any output reads
  runtime::Animation head_;
  std::optional<controls::BlockControls> controls_;
  controls::Controls end_controls_;
  std::vector<std::unique_ptr<AtomicFile>> files_;
  std::vector<std::unique_ptr<FrameWriter>> writers_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Pending> queue_;  // at most kQueued
  bool closing_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace vox::exporting
