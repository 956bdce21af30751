// The registry of backends, and the factory that reads it.
#include "track/tracker.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.h"
#include "track/tracker_registry.h"

namespace vox::track {
namespace {

// A video's frames, counted as the tracker reads them: each pass over them (a rewind after the
// first frame) is a stage of its own, of the container's frame count (0 when it has none).
class CountedFrames final : public FrameSource {
 public:
  CountedFrames(VideoFileSource& inner, const ProgressReporter& progress)
      : inner_(inner), progress_(progress), total_(std::max<int64_t>(inner.info().frame_count, 0)) {
    progress_.Report("tracking", "frames", 0, total_);  // the stage starts with the tracker
  }
  double fps() const override { return inner_.fps(); }
  const std::string& name() const override { return inner_.name(); }
  void Rewind() override {
    if (read_ > 0) ++pass_;
    read_ = 0;
    inner_.Rewind();
  }
  using FrameSource::Next;
  bool Next(cv::Mat* gray, cv::Mat* bgr, double* time_s) override {
    const bool more = inner_.Next(gray, bgr, time_s);
    if (more) ++read_;
    // A count past the header's is the header's mistake: the total grows with it. Without a
    // count in the header the total is told (as the frames read) only at the end of the pass.
    const int64_t total = !more ? read_ : total_ > 0 ? std::max(total_, read_) : 0;
    progress_.Report(pass_ == 1 ? "tracking" : fmt::format("tracking, pass {}", pass_), "frames", read_, total);
    return more;
  }

 private:
  VideoFileSource& inner_;
  const ProgressReporter& progress_;
  int64_t total_;
  int64_t read_ = 0;
  int pass_ = 1;
};

}  // namespace

Tracks Tracker::Track(const std::string& video) const {
  VideoFileSource source(video);
  return Track(source);
}

Tracks Tracker::Track(const std::string& video, const ProgressReporter& progress) const {
  if (!progress) return Track(video);
  VideoFileSource source(video);
  CountedFrames counted(source, progress);
  return Track(counted);
}

void TrackerRegistry::Add(TrackerBackend backend) {
  if (Find(backend.name) != nullptr) Fail("tracker backend '{}' registered twice", backend.name);
  backends_.push_back(std::move(backend));
}

const TrackerBackend* TrackerRegistry::Find(const std::string& name) const {
  for (const TrackerBackend& b : backends_)
    if (b.name == name) return &b;
  return nullptr;
}

const TrackerRegistry& TrackerBackends() {
  // Built on first use (a function-local static: safe from other objects' static constructors).
  static const TrackerRegistry registry = [] {
    TrackerRegistry r;
    RegisterTrackerBackends(r);
    return r;
  }();
  return registry;
}

const std::vector<std::string>& TrackerNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const TrackerBackend& b : TrackerBackends().backends()) n.push_back(b.name);
    return n;
  }();
  return names;
}

std::unique_ptr<Tracker> MakeTracker(const TrackVideoOptions& options) {
  options.Validate();
  return TrackerBackends().Find(options.tracker)->make(options);
}

}  // namespace vox::track
