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

namespace {

// Blocks the writers may lag behind: two keep both threads busy and bound the memory to two
// blocks' points and controls (a few MB).
constexpr std::size_t kQueued = 2;

}  // namespace

BlockExport::~BlockExport() { Stop(); }

void BlockExport::Begin(const runtime::Animation& head, std::int64_t frames) {
  head_ = head;
  if (parts_ != 0) controls_.emplace(model_, MotionVoice(head), frames, MotionControlOptions(head));
  for (BlockOutput& o : outputs_) {
    files_.push_back(std::make_unique<AtomicFile>(o.path));
    ExportRequest r = o.request;
    r.animation = &head_;
    writers_.push_back(WithContext(o.path.string(), [&] { return o.format->Open(r, frames, files_.back()->stream()); }));
  }
  thread_ = std::thread([this] { Write(); });
}

void BlockExport::Block(const runtime::MotionBlock& b) {
  Pending p;
  p.first = b.first;
  p.block.frame_rate = head_.frame_rate;
  p.block.point_names = head_.point_names;
  p.block.silence_energy = head_.silence_energy;
  p.block.samples = head_.samples;
  p.block.sample_rate = head_.sample_rate;
  p.block.states = b.states;
  p.block.confidence = b.confidence;
  p.block.points = b.points;
  p.block.coefficients = b.coefficients;
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < kQueued || error_; });
  if (error_) {
    lock.unlock();
    Stop();
    Rethrow();
  }
  queue_.push_back(std::move(p));
  changed_.notify_all();
}

void BlockExport::Write() {
  for (;;) {
    Pending p;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;  // closing, every block written
      p = std::move(queue_.front());
      queue_.pop_front();
    }
    try {
      // The controls here too: with the text they are half the writers' work (BlockControls is
      // const, and the shapes are only read by End, after this thread has stopped).
      if (controls_) {
        p.controls = controls_->Block(p.block.points, static_cast<Eigen::Index>(p.first), parts_);
        if ((parts_ & controls::kMouth) != 0)
          end_controls_.shapes.insert(end_controls_.shapes.end(), p.controls.shapes.begin(), p.controls.shapes.end());
      }
      for (std::size_t i = 0; i < outputs_.size(); ++i) {
        ExportRequest r = outputs_[i].request;
        r.animation = &p.block;
        r.controls = [&p](unsigned) -> const controls::Controls& { return p.controls; };
        WithContext(outputs_[i].path.string(), [&] { writers_[i]->Block(r, p.first); });
      }
    } catch (...) {
      const std::lock_guard lock(mutex_);
      error_ = std::current_exception();
      queue_.clear();
      changed_.notify_all();
      return;
    }
    const std::lock_guard lock(mutex_);
    changed_.notify_all();  // room in the queue
  }
}

void BlockExport::Stop() {
  {
    const std::lock_guard lock(mutex_);
    closing_ = true;
    changed_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
}

void BlockExport::Rethrow() {
  const std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(error_);
}

void BlockExport::End() {
  Stop();  // every block written, or the error that stopped the writers
  Rethrow();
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
