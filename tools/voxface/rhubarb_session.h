// One run of Rhubarb Lip Sync 1.14's command line, shared by `voxface lipsync` (lipsync_cmd.cpp,
// CLI11 flags) and the `rhubarb` link (rhubarb_link.cpp, Rhubarb's own argument rules): the job
// its flags describe, and Rhubarb's log sinks around the work (rhubarb/src/rhubarb/main.cpp,
// sinks/*.cpp read in the stored source):
//   stderr  --machineReadable: every line one JSON event (start, progress, success, failure,
//           log at --consoleLevel and above); -q: only the log entries at --consoleLevel and
//           above; else "Generating lip sync data for X.", a progress display (progress.h),
//           those log entries as "[Level] message", and "Done.".
//   file    --logFile: every entry at --logLevel and above, "[date time] thread [Level] message"
//           (Rhubarb's SimpleFileFormatter), written as it comes, so a crash leaves what led to it.
// The library's own log lines are entries too (Info and Debug).
#pragma once

#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "progress.h"
#include "voxface/lipsync.hpp"
#include "voxface/voxface.hpp"

namespace vox::cli {

// `s` in ASCII lower case: Rhubarb reads its flags' values case-insensitively (--exportFormat
// TSV, --logLevel debug), and so do its link and `lipsync`.
std::string AsciiLower(std::string_view s);

// Rhubarb's logging::Level, in its order.
enum class RhubarbLevel { kTrace, kDebug, kInfo, kWarn, kError, kFatal };
// Rhubarb's names (Trace, Debug, Info, Warn, Error, Fatal), any case, as its EnumConverter reads
// them; nullopt otherwise.
std::optional<RhubarbLevel> ParseRhubarbLevel(std::string_view text);
std::string_view RhubarbLevelName(RhubarbLevel level);
// Rhubarb's message for a value its enumerations do not know ("X is not a valid Level value."),
// with the names it takes.
std::string NotARhubarbValue(std::string_view value, std::string_view type, std::string_view names);

// Who runs the job: the link reports its own failure on stderr in Rhubarb's words; `voxface
// lipsync` leaves a plain failure to main's one "voxface: error:" line.
enum class RhubarbCaller { kLink, kVoxface };

struct RhubarbJob {
  std::string input, output, dialog, model;
  voxface::LipsyncOptions options;
  voxface::AnimateOptions animate;  // voxface's --warp, --adapt, --no-phonetic (lipsync only)
  bool quiet = false, machine_readable = false;
  RhubarbLevel console_level = RhubarbLevel::kError;  // Rhubarb's default: errors only
  std::string log_file;
  RhubarbLevel log_level = RhubarbLevel::kDebug;  // Rhubarb's default for --logFile
  std::optional<int> threads;                      // --threads: checked (>= 1), as Rhubarb does
  std::vector<std::string> command_line;           // for the log's "Command line:" entry
};

class RhubarbSession {
 public:
  // Sets up the sinks and takes the library's log over; the log file is opened by Run.
  RhubarbSession(const RhubarbJob& job, RhubarbCaller caller);
  ~RhubarbSession();  // gives the library's log back to stderr
  RhubarbSession(const RhubarbSession&) = delete;
  RhubarbSession& operator=(const RhubarbSession&) = delete;

  // The job: the log file opened, the outputs checked, the audio animated, the cues written;
  // throws on failure, after Failure() has reported it (and the caller rethrows or exits 1).
  void Run();
  // A failure before or during Run, on every sink (the console's "[Fatal]" line for the link).
  void Failure(const std::string& reason);
  void Log(RhubarbLevel level, const std::string& message);

 private:
  void Start();
  void Progress(double fraction);
  void Success();
  void ToFile(RhubarbLevel level, const std::string& message);
  void ToConsole(RhubarbLevel level, const std::string& message);
  voxface::ProgressCallback ProgressCallback();

  const RhubarbJob& job_;
  RhubarbCaller caller_;
  std::unique_ptr<voxface::LipsyncEvents> events_;  // --machineReadable
  std::unique_ptr<ProgressDisplay> display_;        // the nice sink's progress, from Start on
  std::ofstream file_;                              // --logFile
  int file_percent_ = -1;                           // the file's last progress entry
  double fraction_ = 0;                             // overall progress so far, never back
  bool failed_ = false;
  std::recursive_mutex mutex_;  // the library logs and reports progress from worker threads
};

}  // namespace vox::cli
