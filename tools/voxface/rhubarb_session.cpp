// Rhubarb Lip Sync's sinks around one lip-sync job (rhubarb_session.h).
#include "rhubarb_session.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "output_check.h"

namespace vox::cli {
namespace {

constexpr std::string_view kLevelNames[] = {"Trace", "Debug", "Info", "Warn", "Error", "Fatal"};

// Where each stage of the library's work sits in Rhubarb's one progress value: the phone decode
// is most of a lip sync's time (2.5 of 3 s for a minute of speech, measured), the analysis and
// the synthesis a little each, the cue file's writing nothing to speak of.
struct StageSpan {
  double start, end;
};
StageSpan SpanOf(std::string_view stage, bool aligned) {
  if (stage == "analysing") return {0.0, 0.15};
  if (stage == "aligning the transcript") return {0.15, 0.35};
  if (stage == "recognising phones") return {aligned ? 0.35 : 0.15, 0.85};
  if (stage == "synthesising") return {0.85, 0.95};
  return {0.95, 1.0};
}

// The dialog as the phonetic stream aligns it; an empty file is no dialog (After Effects' script
// always passes one, empty when its dialog field is).
std::string ReadDialog(const std::string& path, RhubarbSession& session) {
  if (path.empty()) return {};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw voxface::Error(fmt::format("{}: cannot read the dialog file ({})", path, std::strerror(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  if (s.find_first_not_of(" \t\r\n") == std::string::npos) {
    session.Log(RhubarbLevel::kInfo, fmt::format("{}: the dialog file is empty: animating without dialog", path));
    return {};
  }
  return s;
}

}  // namespace

std::string AsciiLower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}


std::optional<RhubarbLevel> ParseRhubarbLevel(std::string_view text) {
  for (std::size_t i = 0; i < std::size(kLevelNames); ++i)
    if (AsciiLower(text) == AsciiLower(kLevelNames[i])) return static_cast<RhubarbLevel>(i);
  return std::nullopt;
}

std::string_view RhubarbLevelName(RhubarbLevel level) { return kLevelNames[static_cast<int>(level)]; }

std::string NotARhubarbValue(std::string_view value, std::string_view type, std::string_view names) {
  return fmt::format("{} is not a valid {} value (use {}).", value, type, names);
}

RhubarbSession::RhubarbSession(const RhubarbJob& job, RhubarbCaller caller) : job_(job), caller_(caller) {
  if (job_.machine_readable)
    events_ = std::make_unique<voxface::LipsyncEvents>(std::cerr, std::string(RhubarbLevelName(job_.console_level)));
  // The library's lines become entries; it produces only those some sink keeps.
  voxface::SetLogCallback([this](voxface::LogLevel level, const std::string& message) {
    Log(level == voxface::LogLevel::kDebug ? RhubarbLevel::kDebug : RhubarbLevel::kInfo, message);
  });
  const RhubarbLevel lowest = job_.log_file.empty() ? job_.console_level : std::min(job_.console_level, job_.log_level);
  voxface::SetLogLevel(lowest <= RhubarbLevel::kDebug  ? voxface::LogLevel::kDebug
                       : lowest <= RhubarbLevel::kInfo ? voxface::LogLevel::kInfo
                                                       : voxface::LogLevel::kQuiet);
}

RhubarbSession::~RhubarbSession() {
  display_.reset();
  voxface::SetLogCallback({});
}

void RhubarbSession::ToFile(RhubarbLevel level, const std::string& message) {
  if (!file_.is_open() || level < job_.log_level) return;
  // Rhubarb's SimpleFileFormatter: local time, the thread's number (the main thread is 1), level.
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%F %H:%M:%S", &local);
  file_ << fmt::format("[{}] 1 [{}] {}\n", stamp, RhubarbLevelName(level), message) << std::flush;
}

void RhubarbSession::ToConsole(RhubarbLevel level, const std::string& message) {
  if (events_) return events_->Log(std::string(RhubarbLevelName(level)), message);  // filters by level
  if (level < job_.console_level) return;
  const std::string line = fmt::format("[{}] {}", RhubarbLevelName(level), message);
  if (display_) return display_->Log(line);
  std::fprintf(stderr, "%s\n", line.c_str());
}

void RhubarbSession::Log(RhubarbLevel level, const std::string& message) {
  const std::lock_guard lock(mutex_);
  ToFile(level, message);
  ToConsole(level, message);
}

void RhubarbSession::Start() {
  const std::lock_guard lock(mutex_);
  ToFile(RhubarbLevel::kInfo, fmt::format("Application startup. Input file: {}.", job_.input));
  if (events_) {
    events_->Start(job_.input);
  } else if (!job_.quiet) {
    std::fprintf(stderr, "Generating lip sync data for %s.\n", job_.input.c_str());
    ProgressDisplay::Settings settings = ProgressDisplay::DefaultSettings();
    settings.style = isatty(STDERR_FILENO) ? ProgressStyle::kBar : ProgressStyle::kLines;
    settings.capture_log = false;  // this session routes the library's log (Log above)
    settings.prefix = caller_ == RhubarbCaller::kLink ? "rhubarb: " : "voxface: ";
    display_ = std::make_unique<ProgressDisplay>(settings);
  }
  std::string line;
  for (const std::string& arg : job_.command_line) line += (line.empty() ? "\"" : " \"") + arg + "\"";
  ToFile(RhubarbLevel::kDebug, "Command line: " + line);
  ToConsole(RhubarbLevel::kDebug, "Command line: " + line);
}

void RhubarbSession::Progress(double fraction) {
  fraction_ = std::max(fraction_, std::clamp(fraction, 0.0, 1.0));
  if (events_) events_->Progress(fraction_);
  // The file hears each whole percent once, as the machine-readable stream does.
  const int percent = static_cast<int>(fraction_ * 100);
  if (percent > file_percent_ && job_.log_level <= RhubarbLevel::kTrace) {
    file_percent_ = percent;
    ToFile(RhubarbLevel::kTrace, fmt::format("Progress: {}%", percent));
  }
}

voxface::ProgressCallback RhubarbSession::ProgressCallback() {
  return [this, aligned = false](const voxface::Progress& p) mutable {
    const std::lock_guard lock(mutex_);
    if (display_) display_->Update(p);
    aligned = aligned || p.stage == "aligning the transcript";
    const StageSpan span = SpanOf(p.stage, aligned);
    const double part = p.total > 0 ? static_cast<double>(p.done) / static_cast<double>(p.total) : 0.0;
    Progress(span.start + (span.end - span.start) * part);
  };
}

void RhubarbSession::Success() {
  const std::lock_guard lock(mutex_);
  Progress(1.0);
  display_.reset();
  ToFile(RhubarbLevel::kInfo, "Application terminating normally.");
  if (events_) events_->Success();
  else if (!job_.quiet) std::fprintf(stderr, "Done.\n");
}

void RhubarbSession::Failure(const std::string& reason) {
  const std::lock_guard lock(mutex_);
  if (failed_) return;
  failed_ = true;
  display_.reset();
  const std::string message = "Application terminating with error: " + reason;
  ToFile(RhubarbLevel::kFatal, message);
  if (events_) events_->Failure(reason);
  // Fatal passes every --consoleLevel. `voxface lipsync` leaves the line to main.
  else if (caller_ == RhubarbCaller::kLink) std::fprintf(stderr, "[Fatal] %s\n", message.c_str());
}

void RhubarbSession::Run() {
  try {
    namespace fs = std::filesystem;
    if (!job_.log_file.empty()) {
      std::error_code ec;
      if (fs::exists(job_.log_file, ec) && fs::equivalent(job_.log_file, job_.input, ec))
        throw voxface::Error(job_.log_file + ": the log file would overwrite the input");
      if (!job_.output.empty() && job_.log_file == job_.output)
        throw voxface::Error(job_.log_file + ": the log file and the output are the same file");
      file_.open(job_.log_file, std::ios::trunc);
      if (!file_) throw voxface::Error(fmt::format("{}: cannot write the log file ({})", job_.log_file, std::strerror(errno)));
    }
    // Checked once the sinks are up, where Rhubarb checks them: a bad value reaches the log file.
    if (job_.threads && *job_.threads < 1) throw voxface::Error("Thread count must be 1 or higher.");
    voxface::CheckLipsyncOptions(job_.options);
    CheckOutputPath(job_.output, {job_.input});
    Start();
    voxface::AnimateOptions animate = job_.animate;
    animate.transcript = ReadDialog(job_.dialog, *this);
    const voxface::Model model = job_.model.empty() ? voxface::Model::Default() : voxface::Model::Load(job_.model);
    Log(RhubarbLevel::kInfo, "Starting animation.");
    const voxface::Motion motion = voxface::Animator(model, animate).AnimateFile(job_.input, ProgressCallback());
    Log(RhubarbLevel::kInfo, "Done animating.");
    Log(RhubarbLevel::kInfo, "Starting export.");
    if (job_.output.empty()) {
      voxface::WriteLipsync(motion, job_.input, job_.options, std::cout);
      std::cout.flush();
    } else {
      voxface::WriteLipsyncFile(motion, job_.input, job_.options, job_.output);
    }
    Log(RhubarbLevel::kInfo, "Done exporting.");
    Success();
  } catch (const std::exception& e) {
    Failure(e.what());
    throw;
  }
}

}  // namespace vox::cli
