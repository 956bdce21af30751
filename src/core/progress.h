// How far a long computation has got (an hour of audio to analyse, a minute of video to encode,
// a video to track), reported as it goes so that a caller can draw a progress bar or a
// Rhubarb --machineReadable "progress" event: the public API's voxface::ProgressCallback. Passed
// down explicitly, as an argument, rather than held in a global: one Animator may animate several
// inputs on several threads at once, each with its own bar.
//
//   ProgressReporter progress([](std::string_view stage, std::string_view unit, int64_t done,
//                                int64_t total) { ... });
//   for (int t = 0; t < frames; ++t) { Render(t); progress.Report("writing out.mp4", "frames", t + 1, frames); }
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace vox {

class ProgressReporter {
 public:
  // `done` of `total` units of `stage` (total 0: not known in advance). Called as the work goes,
  // often (every block of frames): a callback should return quickly and throttle its drawing.
  using Callback = std::function<void(std::string_view stage, std::string_view unit, int64_t done, int64_t total)>;

  ProgressReporter();  // reports nothing
  explicit ProgressReporter(Callback callback);
  // Declared here and defined in progress.cpp, so the one definition of each is libvoxface's
  // (libvoxface_train copies reporters into its trackers and encoders).
  ProgressReporter(const ProgressReporter& other);
  ProgressReporter(ProgressReporter&& other) noexcept;
  ProgressReporter& operator=(const ProgressReporter& other);
  ProgressReporter& operator=(ProgressReporter&& other) noexcept;
  ~ProgressReporter();

  // Whether anyone listens (work that costs something to measure can skip it). Out of line, as
  // the special members: one definition, libvoxface's.
  explicit operator bool() const;

  // Passes one report on. Thread-safe: reports from worker threads (the phone decoders, the
  // trackers) reach the callback one at a time, never concurrently, and `done` is clamped to
  // [0, total] so a rounding slip never shows 101 %.
  void Report(std::string_view stage, std::string_view unit, int64_t done, int64_t total) const;

 private:
  struct Shared;
  std::shared_ptr<Shared> shared_;  // shared by copies: one lock for all of them
};

}  // namespace vox
