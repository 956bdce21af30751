// The CLI's progress display (progress.h).
#include "progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

namespace vox::cli {
namespace {

using std::chrono::steady_clock;

// A bar redraws at each whole percent, and at least this often while a slow stage creeps.
constexpr std::chrono::milliseconds kRedraw{100};
constexpr int kMinBar = 10, kMaxBar = 30;  // the bar's width in columns, within what the line leaves
constexpr std::size_t kStageWidth = 18;   // the stage's name, padded or cut, so bars line up
constexpr double kMeasured = 0.5;          // seconds of a stage before its rate and ETA show

double Seconds(steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

// A test's setting in seconds ("0", "0.5"); the default when unset or not a number >= 0.
std::chrono::milliseconds EnvSeconds(const char* name, std::chrono::milliseconds fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const double s = std::strtod(text, &end);
  if (*end != '\0' || !(s >= 0 && s < 1e6)) return fallback;
  return std::chrono::milliseconds(std::llround(s * 1000));
}

std::string Rate(double per_second) {
  if (!(per_second > 0)) return "--";
  return per_second >= 100 ? fmt::format("{:.0f}", per_second)
         : per_second >= 10 ? fmt::format("{:.1f}", per_second)
                            : fmt::format("{:.2f}", per_second);
}

}  // namespace

std::string ProgressDisplay::Eta(const Stage& s, double elapsed, double rate) {
  // The rest at the stage's rate so far; unknown until something is done.
  if (s.done <= 0 || elapsed <= 0 || rate <= 0) return "--:--";
  return FormatDuration(static_cast<double>(s.total - s.done) / rate);
}

std::string FormatDuration(double seconds) {
  const auto s = static_cast<long long>(std::max(0.0, std::round(seconds)));
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

ProgressStyle DefaultProgressStyle() {
  if (voxface::GetLogLevel() == voxface::LogLevel::kQuiet) return ProgressStyle::kNone;
  const char* term = std::getenv("TERM");
  // A terminal that cannot move the cursor back (TERM=dumb, Emacs' shell) gets lines too.
  const bool dumb = term != nullptr && std::string_view(term) == "dumb";
  return isatty(STDERR_FILENO) && !dumb ? ProgressStyle::kBar : ProgressStyle::kLines;
}

ProgressDisplay::Settings ProgressDisplay::DefaultSettings() {
  Settings s;
  s.style = DefaultProgressStyle();
  s.after = EnvSeconds("VOXFACE_PROGRESS_AFTER", s.after);
  s.every = EnvSeconds("VOXFACE_PROGRESS_EVERY", s.every);
  winsize size{};
  if (s.style == ProgressStyle::kBar && ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col >= 20)
    s.width = size.ws_col;
  return s;
}

ProgressDisplay::ProgressDisplay() : ProgressDisplay(DefaultSettings()) {}

ProgressDisplay::ProgressDisplay(Settings settings)
    : ProgressDisplay(
          std::move(settings),
          [](std::string_view text) {
            std::fwrite(text.data(), 1, text.size(), stderr);
            std::fflush(stderr);
          },
          [] { return steady_clock::now(); }) {
  // The library's own lines (a VTLN warp chosen, a transcript not used) would land inside the
  // bar: printed above it instead.
  if (settings_.style == ProgressStyle::kBar && settings_.capture_log) {
    voxface::SetLogCallback([this](voxface::LogLevel, const std::string& message) { Log(message); });
    owns_log_ = true;
  }
}

ProgressDisplay::ProgressDisplay(Settings settings, Output output, Clock clock)
    : settings_(std::move(settings)), output_(std::move(output)), clock_(std::move(clock)) {
  begin_ = clock_();
}

ProgressDisplay::~ProgressDisplay() {
  if (owns_log_) voxface::SetLogCallback({});
  Close();
}

voxface::ProgressCallback ProgressDisplay::callback() {
  if (settings_.style == ProgressStyle::kNone) return {};
  return [this](const voxface::Progress& p) { Update(p); };
}

void ProgressDisplay::Close() {
  const std::lock_guard lock(mutex_);
  if (bar_open_) output_("\n");
  bar_open_ = false;
}

void ProgressDisplay::Log(const std::string& message) {
  const std::lock_guard lock(mutex_);
  if (bar_open_) output_("\r\x1b[K");
  output_(message + "\n");
  if (bar_open_) Draw(false);
}

void ProgressDisplay::Update(const voxface::Progress& p) {
  const std::lock_guard lock(mutex_);
  if (settings_.style == ProgressStyle::kNone) return;
  const auto now = clock_();
  if (p.stage != stage_.name) {
    // A new stage: the last one's bar stays on its own line as it last stood.
    if (bar_open_) output_("\n");
    bar_open_ = false;
    stage_ = Stage{p.stage, p.unit, 0, 0, now, now, now, -1, false, false};
  }
  if (stage_.finished) return;
  // Worker threads may report out of order: the display never goes back.
  stage_.done = std::max(stage_.done, p.done);
  stage_.total = p.total;
  if (now - begin_ < settings_.after) return;
  const bool complete = stage_.total > 0 && stage_.done >= stage_.total;
  // Moved since last shown: a whole percent, or any unit when the total is not known.
  const int64_t mark = stage_.total > 0 ? stage_.done * 100 / stage_.total : stage_.done;
  const bool moved = mark != stage_.last_mark;
  if (settings_.style == ProgressStyle::kBar) {
    if (complete || moved || now - stage_.last_draw >= kRedraw) {
      stage_.last_draw = now;
      stage_.last_mark = mark;
      Draw(complete);
    }
  } else if (complete ? stage_.shown : now - stage_.last_line >= settings_.every && moved) {
    // Lines: one each `every` of a stage (none for a stage shorter than that), when the work has
    // moved, and one when a stage that printed ends.
    stage_.last_line = now;
    stage_.last_mark = mark;
    PrintLine(complete);
  }
  stage_.finished = complete;
}

void ProgressDisplay::Draw(bool final) {
  std::string text = Describe(final, true);
  // One column short of the width: a line that fills it would wrap, and \r would then redraw
  // only its second half.
  const auto room = static_cast<std::size_t>(std::max(20, settings_.width - 1));
  if (text.size() > room) text.resize(room);
  output_("\r" + text + "\x1b[K" + (final ? "\n" : ""));
  bar_open_ = !final;
  stage_.shown = true;
}

void ProgressDisplay::PrintLine(bool final) {
  output_(settings_.prefix + Describe(final, false) + "\n");
  stage_.shown = true;
}

std::string ProgressDisplay::Describe(bool final, bool with_bar) const {
  const Stage& s = stage_;
  const double elapsed = Seconds(clock_() - s.start);
  // A rate from the first moments of a stage is noise (a frame in a microsecond): shown from
  // kMeasured on, and at the end.
  const bool measured = elapsed >= kMeasured || (final && elapsed > 0);
  const double rate = measured ? static_cast<double>(s.done) / elapsed : 0;
  const bool known = s.total > 0;
  const int percent = known ? static_cast<int>(s.done * 100 / s.total) : 0;
  // The count padded to the total's digits, so the bar keeps its width as the count grows.
  const int digits = static_cast<int>(std::to_string(s.total).size());
  const std::string count = known ? fmt::format("{:>{}}/{} {}", s.done, digits, s.total, s.unit)
                                  : fmt::format("{} {}", s.done, s.unit);
  if (!with_bar) {
    // A log line: every field named.
    std::string line = known ? fmt::format("{}: {}/{} {} ({}%)", s.name, s.done, s.total, s.unit, percent)
                             : fmt::format("{}: {} {}", s.name, s.done, s.unit);
    if (final) return fmt::format("{} in {}, {} {}/s", line, FormatDuration(elapsed), Rate(rate), s.unit);
    line = fmt::format("{}, {} elapsed, {} {}/s", line, FormatDuration(elapsed), Rate(rate), s.unit);
    if (known) line = fmt::format("{}, ETA {}", line, Eta(s, elapsed, rate));
    return line;
  }
  // The bar's line, in the terminal's width: the stage, the percent, the bar filling what the
  // other fields leave, the count, the time taken, and done-in or the ETA.
  std::string name = s.name.substr(0, kStageWidth);
  name.resize(kStageWidth, ' ');
  const std::string tail = final    ? fmt::format("{}  done in {}  {}/s", count, FormatDuration(elapsed), Rate(rate))
                           : known  ? fmt::format("{}  {} ETA {}  {}/s", count, FormatDuration(elapsed),
                                                  Eta(s, elapsed, rate), Rate(rate))
                                    : fmt::format("{}  {}  {}/s", count, FormatDuration(elapsed), Rate(rate));
  if (!known) return fmt::format("{} {}", name, tail);
  // The room from the count's width (padded, so fixed for the stage) and a fixed allowance for
  // the times and the rate, so the bar keeps its width as they change.
  constexpr int kTimes = 26;  // "  12:34 ETA 12:34  12345/s"
  const int room = settings_.width - 1 - static_cast<int>(name.size() + count.size()) - kTimes - 9;
  const int width = std::clamp(room, kMinBar, kMaxBar);
  const auto filled = static_cast<std::size_t>(s.done * width / s.total);
  return fmt::format("{} {:3}% [{}{}] {}", name, percent, std::string(filled, '#'),
                     std::string(static_cast<std::size_t>(width) - filled, '-'), tail);
}

}  // namespace vox::cli
