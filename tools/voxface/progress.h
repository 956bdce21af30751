// Progress on stderr for the CLI's long work (a minute of audio to .mp4, a video to track, a
// corpus to train on), from the library's reports (voxface::ProgressCallback): a bar redrawn in
// place when stderr is a terminal, otherwise a plain line every 10 s of a stage (a log stays
// short: a stage done within 10 s prints none), and nothing with -q. Nothing shows for work done
// within 2 s. Each stage ("analysing", "recognising phones", "writing speech.mp4") gets its own
// bar: frames done of the total, the time the stage has taken, its rate and the time it still
// needs (ETA).
//
//   ProgressDisplay progress;                       // the style from -q and isatty(stderr)
//   animator.AnimateFile(path, progress.callback());
//
// VOXFACE_PROGRESS_AFTER=SECONDS and VOXFACE_PROGRESS_EVERY=SECONDS change the 2 s and the 10 s
// (0 and 0: every stage shown at once, a plain line at each whole percent, as the tests need).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "voxface/voxface.hpp"

namespace vox::cli {

enum class ProgressStyle { kNone, kBar, kLines };

// kNone when the log is quiet (-q), kBar when stderr is a terminal, else kLines.
ProgressStyle DefaultProgressStyle();

class ProgressDisplay {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;
  using Output = std::function<void(std::string_view text)>;
  struct Settings {
    ProgressStyle style = ProgressStyle::kLines;
    std::chrono::milliseconds after{2000};  // quiet before this much work
    std::chrono::milliseconds every{10000};  // between plain lines
    int width = 80;                          // the terminal's columns (the bar never wraps)
    std::string prefix = "voxface: ";        // before each plain line
    // Whether a bar takes the library's log lines over (to print them above itself); false for a
    // caller that routes the log itself and passes the lines to Log().
    bool capture_log = true;
  };
  // From the environment and the terminal: DefaultProgressStyle(), VOXFACE_PROGRESS_AFTER and
  // _EVERY, stderr's width.
  static Settings DefaultSettings();

  // Writes to stderr; while a bar is shown, the library's log lines are printed above it.
  ProgressDisplay();
  explicit ProgressDisplay(Settings settings);
  // For tests: the text goes to `output`, the time comes from `clock`.
  ProgressDisplay(Settings settings, Output output, Clock clock);
  ~ProgressDisplay();  // ends a bar's line; gives the log back to stderr
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

  // What to hand the library; valid while this display lives.
  voxface::ProgressCallback callback();
  void Update(const voxface::Progress& progress);
  // A log line while a bar may be drawn: the bar cleared, the line written, the bar redrawn.
  void Log(const std::string& message);
  // Ends the current bar's line, if one is drawn (before printing anything else on stderr).
  void Close();

 private:
  struct Stage {
    std::string name, unit;
    int64_t done = 0, total = 0;
    std::chrono::steady_clock::time_point start, last_draw, last_line;
    int64_t last_mark = -1;  // the percent (or, of an unknown total, the count) last shown
    bool shown = false, finished = false;
  };
  void Draw(bool final);
  void PrintLine(bool final);
  std::string Describe(bool final, bool with_bar) const;
  static std::string Eta(const Stage& stage, double elapsed, double rate);

  Settings settings_;
  Output output_;
  Clock clock_;
  std::chrono::steady_clock::time_point begin_;
  Stage stage_;
  bool bar_open_ = false;  // a bar is drawn on the current line
  bool owns_log_ = false;
  std::recursive_mutex mutex_;  // the library's log and progress come from different threads
};

// "0:07", "12:34", "1:02:03".
std::string FormatDuration(double seconds);

}  // namespace vox::cli
