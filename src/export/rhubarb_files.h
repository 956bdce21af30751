// Rhubarb Lip Sync 1.14's output, byte for byte, so tools that parse Rhubarb (Blender and Godot
// add-ons, Moho, OpenToonz, Spine) read ours unchanged: the four export formats of
// rhubarb/src/exporters/ (TsvExporter, XmlExporter, JsonExporter, DatExporter) and the
// `--machineReadable` JSON lines on stderr (rhubarb/src/rhubarb/sinks.cpp
// MachineReadableStderrSink, semanticEntries.cpp). Times are whole centiseconds printed "%.2f".
// docs/lipsync-formats.md shows each format. One file per format (rhubarb_tsv.cpp, _xml, _json,
// _dat), each also the registry's format "rhubarb-tsv" (.tsv), "rhubarb-xml" (.xml),
// "rhubarb-json" (.rhubarb.json: .json is the motion) and "rhubarb-dat" (.dat); this file's
// .cpp holds what they share, rhubarb_events.cpp the event lines.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "controls/mouth_cues.h"
#include "export/format.h"
#include "runtime/animate.h"

namespace vox::exporting {

enum class RhubarbFormat { kTsv, kXml, kJson, kDat };

// "tsv", "xml", "json", "dat", case-insensitive (Rhubarb's -f/--exportFormat); nullopt otherwise.
std::optional<RhubarbFormat> ParseRhubarbFormat(std::string_view name);

struct RhubarbExportOptions {
  RhubarbFormat format = RhubarbFormat::kTsv;  // Rhubarb's default -f
  // --extendedShapes (default "GHX", all nine): gives the closing shape of TSV and DAT and the
  // placeholder cue of an empty XML/JSON animation — X, or A when X is not allowed. The cues'
  // own shapes are written as given, as Rhubarb does; restrict them first (RestrictToShapeSet).
  controls::ShapeSet target_shapes = controls::ShapeSet::All();
  double dat_frame_rate = 24.0;        // --datFrameRate; Rhubarb accepts 24 to 100
  bool dat_use_preston_blair = false;  // --datUsePrestonBlair
};

// The cues are contiguous and start at 0, as MakeMouthCues gives them; the animation's end (and
// XML/JSON's duration) is the last cue's end. Every time is first rounded to whole centiseconds.
// `sound_file` goes into XML and JSON metadata as is; Rhubarb writes the absolute path there
// (RhubarbSoundFile). Throws vox::Error for a DAT frame rate outside 24-100 (Rhubarb's message)
// and for a sound file name that is not UTF-8 (Rhubarb's escaping converts it to UTF-16).
void WriteRhubarb(const std::vector<controls::MouthCue>& cues, std::string_view sound_file,
                  const RhubarbExportOptions& options, std::ostream& out);
// The four writers WriteRhubarb chooses from.
void WriteRhubarbTsv(const std::vector<controls::MouthCue>& cues, const RhubarbExportOptions& options,
                     std::ostream& out);
void WriteRhubarbXml(const std::vector<controls::MouthCue>& cues, std::string_view sound_file,
                     const RhubarbExportOptions& options, std::ostream& out);
void WriteRhubarbJson(const std::vector<controls::MouthCue>& cues, std::string_view sound_file,
                      const RhubarbExportOptions& options, std::ostream& out);
void WriteRhubarbDat(const std::vector<controls::MouthCue>& cues, const RhubarbExportOptions& options,
                     std::ostream& out);

// The writer's options from a request's settings (--extendedShapes, the DAT settings). Throws
// vox::Error with Rhubarb's wording for a letter that names no shape or a DAT rate outside 24-100.
RhubarbExportOptions RhubarbOptions(RhubarbFormat format, const ExportSettings& settings);

// The animation's per-frame mouth shapes (controls::Controls::shapes) as Rhubarb's timed cues,
// restricted to options.target_shapes, ending with the audio: what the cue files write.
std::vector<controls::MouthCue> RhubarbCues(const runtime::Animation& animation,
                                            const std::vector<controls::MouthShape>& shapes,
                                            const RhubarbExportOptions& options);

// A Rhubarb cue file as a registry format: the motion's per-frame mouth shapes (the controls'
// mouth group alone is computed) through Rhubarb's timing rules restricted to --extendedShapes
// (controls/mouth_cues.h), ending with the audio, written by WriteRhubarb; the sound file in the
// metadata is the request's audio path made absolute (RhubarbSoundFile).
class RhubarbCueFormat final : public BlockFormat {
 public:
  RhubarbCueFormat(RhubarbFormat format, std::string name, std::string extension)
      : format_(format), name_(std::move(name)), extension_(std::move(extension)) {}
  std::string name() const override { return name_; }
  std::vector<std::string> extensions() const override { return {extension_}; }
  Needs needs() const override { return {.controls = controls::kMouth}; }
  std::unique_ptr<FrameWriter> Open(const ExportRequest& head, std::int64_t frames, std::ostream& out) const override;

 private:
  RhubarbFormat format_;
  std::string name_, extension_;
};
std::shared_ptr<const Format> MakeRhubarbTsvFormat();
std::shared_ptr<const Format> MakeRhubarbXmlFormat();
std::shared_ptr<const Format> MakeRhubarbJsonFormat();
std::shared_ptr<const Format> MakeRhubarbDatFormat();

// What Rhubarb puts in metadata.soundFile: std::filesystem::absolute(path), UTF-8, not normalised.
std::string RhubarbSoundFile(const std::filesystem::path& path);

// The Preston Blair name DAT writes with --datUsePrestonBlair: A MBP, B etc, C E, D AI, E O, F U,
// G FV, H L, X rest.
std::string_view PrestonBlairName(controls::MouthShape shape);

// Rhubarb's escapeJsonString (tools/stringTools.cpp): the UTF-8 text as UTF-16 units; quote,
// backslash, \b \f \n \r \t by name, every other unit below 0x20 or from 0x80 up as \uXXXX
// (lowercase hex, surrogates separately). Throws vox::Error for invalid UTF-8.
std::string EscapeJsonLikeRhubarb(std::string_view utf8);

// Rhubarb's logging::Level, in its order; the names print as "Trace" ... "Fatal".
enum class RhubarbLogLevel { kTrace, kDebug, kInfo, kWarn, kError, kFatal };

// helpers the four writers share (rhubarb_files.cpp).
namespace rhubarb {
// Rhubarb's times are whole centiseconds (its timeline runs at 100 fps).
std::int64_t Centiseconds(double seconds);
// exporters' formatDuration (tools.cpp): "{:.2f}" of the centiseconds as seconds.
std::string Time(std::int64_t cs);
// The closing shape of TSV and DAT and the placeholder cue (exporterTools.cpp dummyShapeIfEmpty).
controls::MouthShape ClosedShape(const RhubarbExportOptions& o);
struct Span {
  std::int64_t start = 0, end = 0;  // the animation's range, in centiseconds
};
Span RangeOf(const std::vector<controls::MouthCue>& cues);
// XML and JSON never write an empty cue list: a zero-length closed mouth at 0 stands in.
std::vector<controls::MouthCue> NonEmpty(const std::vector<controls::MouthCue>& cues, const RhubarbExportOptions& o);
}  // namespace rhubarb

// The `--machineReadable` event stream: one JSON object per line, flushed at once so that a
// listening application gets it immediately; every object also carries "log": {level, message}.
class RhubarbEventWriter {
 public:
  // `min_level` is --consoleLevel (Rhubarb's default Error); it filters only Log().
  explicit RhubarbEventWriter(std::ostream& out,
                              RhubarbLogLevel min_level = RhubarbLogLevel::kError)
      : out_(out), min_level_(min_level) {}

  // `input_file` as given on the command line (Rhubarb does not make it absolute here).
  void Start(std::string_view input_file);
  // `progress` in [0, 1]; written only when its whole percent rises, so at most 101 lines.
  void Progress(double progress);
  void Success();
  void Failure(std::string_view reason);
  void Log(RhubarbLogLevel level, std::string_view message);

 private:
  void Line(std::string_view type_and_fields, RhubarbLogLevel level, std::string_view message);

  std::ostream& out_;
  RhubarbLogLevel min_level_;
  int last_percent_ = -1;
};

}  // namespace vox::exporting
