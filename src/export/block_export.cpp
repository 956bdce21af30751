#include "export/block_export.h"

#include "core/error.h"

namespace vox::exporting {

controls::ControlOptions MotionControlOptions(const runtime::Animation& motion) {
  controls::ControlOptions options;
  options.voicing.silence_energy = motion.silence_energy;  // digital silence is silent
  return options;
}

controls::VoiceEvidence MotionVoice(const runtime::Animation& motion) {
  return controls::VoiceEvidence(motion.energy, motion.periodicity);
}

double MotionDuration(const runtime::Animation& motion) {
  return motion.sample_rate > 0 ? static_cast<double>(motion.samples) / motion.sample_rate : 0.0;
}

BlockExport::BlockExport(const model::VoxfaceModel& model, std::vector<BlockOutput> outputs)
    : model_(model), outputs_(std::move(outputs)) {
  for (const BlockOutput& o : outputs_) {
    if (!o.format->blockwise())
      Fail("{}: the {} format needs the whole motion at once, not block by block", o.path.string(), o.format->name());
    parts_ |= o.format->needs().controls;
  }
}

void BlockExport::Begin(const runtime::Animation& head, std::int64_t frames) {
  head_ = head;
  block_.frame_rate = head.frame_rate;
  block_.point_names = head.point_names;
  block_.silence_energy = head.silence_energy;
  block_.samples = head.samples;
  block_.sample_rate = head.sample_rate;
  if (parts_ != 0) controls_.emplace(model_, MotionVoice(head), frames, MotionControlOptions(head));
  for (BlockOutput& o : outputs_) {
    files_.push_back(std::make_unique<AtomicFile>(o.path));
    ExportRequest r = o.request;
    r.animation = &head_;
    writers_.push_back(WithContext(o.path.string(), [&] { return o.format->Open(r, frames, files_.back()->stream()); }));
  }
}

void BlockExport::Block(const runtime::MotionBlock& b) {
  block_.states = b.states;
  block_.confidence = b.confidence;
  block_.points = b.points;
  block_.coefficients = b.coefficients;
  if (controls_) {
    block_controls_ = controls_->Block(b.points, static_cast<Eigen::Index>(b.first), parts_);
    if ((parts_ & controls::kMouth) != 0)
      end_controls_.shapes.insert(end_controls_.shapes.end(), block_controls_.shapes.begin(), block_controls_.shapes.end());
  }
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    ExportRequest r = outputs_[i].request;
    r.animation = &block_;
    r.controls = [this](unsigned) -> const controls::Controls& { return block_controls_; };
    WithContext(outputs_[i].path.string(), [&] { writers_[i]->Block(r, b.first); });
  }
}

void BlockExport::End() {
  // The cues over every frame's shape, ending with the audio (as ComputeControls times them).
  if ((parts_ & controls::kMouth) != 0)
    end_controls_.cues = controls::TimedCues(end_controls_.shapes, head_.frame_rate.value(),
                                             MotionControlOptions(head_).cues, MotionDuration(head_));
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    ExportRequest r = outputs_[i].request;
    r.animation = &head_;
    r.controls = [this](unsigned) -> const controls::Controls& { return end_controls_; };
    WithContext(outputs_[i].path.string(), [&] { writers_[i]->Finish(r); });
  }
  for (const std::unique_ptr<AtomicFile>& f : files_) f->Commit();
}

}  // namespace vox::exporting
