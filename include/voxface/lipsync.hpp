// Rhubarb Lip Sync 1.14's output from voxface motion (libvoxface): mouth cues A-H, X in its TSV,
// XML, JSON and Moho/OpenToonz DAT formats, byte for byte, and its `--machineReadable` event
// lines, so tools that read Rhubarb read voxface unchanged (`voxface lipsync`, docs/lipsync.md).
#pragma once

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "voxface/export.h"
#include "voxface/voxface.hpp"

namespace voxface {

struct LipsyncOptions {
  std::string format = "tsv";            // tsv, xml, json or dat (Rhubarb's -f)
  std::string extended_shapes = "GHX";   // Rhubarb's --extendedShapes; "" = A-F only
  double dat_frame_rate = 24;            // --datFrameRate, 24-100
  bool dat_use_preston_blair = false;    // --datUsePrestonBlair
};

// Throws Error for an unknown format, a bad shape letter or a DAT rate outside 24-100, with
// Rhubarb's wording; call before the work so a typo costs nothing.
VOXFACE_API void CheckLipsyncOptions(const LipsyncOptions& options);

// The motion's per-frame mouth shapes through Rhubarb's timing rules, restricted to the
// options' shapes.
VOXFACE_API std::vector<Motion::MouthCue> LipsyncCues(const Motion& motion, const LipsyncOptions& options = {});

// Writes the cues in options.format; `sound_file` is the input as given (XML and JSON metadata
// carry its absolute path, as Rhubarb's do).
VOXFACE_API void WriteLipsync(const Motion& motion, const std::string& sound_file, const LipsyncOptions& options,
                              std::ostream& out);
// The same into a file, written whole or not at all (a failure leaves no file at `path`).
VOXFACE_API void WriteLipsyncFile(const Motion& motion, const std::string& sound_file,
                                  const LipsyncOptions& options, const std::string& path);

// Rhubarb's `--machineReadable` stream: one JSON object per line (start, progress, success,
// failure, log), flushed at once.
class VOXFACE_API LipsyncEvents {
 public:
  explicit LipsyncEvents(std::ostream& out);
  // `console_level` is Rhubarb's --consoleLevel, one of the level names below (case as
  // Rhubarb's, any): Log() writes the entries at or above it. Throws Error for another name.
  LipsyncEvents(std::ostream& out, const std::string& console_level);
  ~LipsyncEvents();
  void Start(const std::string& input_file);
  void Progress(double fraction);  // in [0, 1]; written when its whole percent rises
  void Success();
  void Failure(const std::string& reason);
  // Rhubarb's levels: "Trace", "Debug", "Info", "Warn", "Error", "Fatal"; below the console level
  // (Error unless given, as Rhubarb's default --consoleLevel) filtered out.
  void Log(const std::string& level, const std::string& message);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace voxface
