// voxface lip sync (include/voxface/lipsync.hpp): a thin convenience over the export stage's
// Rhubarb formats (export/rhubarb_files.h, "rhubarb-tsv" ... "rhubarb-dat"), which `voxface
// animate -o x.tsv` writes too: the motion's per-frame mouth shapes through Rhubarb's timing
// rules, restricted to --extendedShapes, in Rhubarb's own bytes.
#include "voxface/lipsync.hpp"

#include <optional>
#include <utility>

#include "api/internal.h"
#include "core/file_format.h"
#include "export/registry.h"
#include "export/rhubarb_files.h"

namespace voxface {
namespace {

vox::exporting::RhubarbFormat Parse(const LipsyncOptions& o) {
  const auto format = vox::exporting::ParseRhubarbFormat(o.format);
  if (!format) vox::Fail("'{}' is not a valid ExportFormat value (use tsv, xml, json or dat).", o.format);
  return *format;
}

ExportContext Context(const std::string& sound_file, const LipsyncOptions& o) {
  ExportContext c;
  c.audio_path = sound_file;
  c.extended_shapes = o.extended_shapes;
  c.dat_frame_rate = o.dat_frame_rate;
  c.dat_use_preston_blair = o.dat_use_preston_blair;
  return c;
}

// The options checked (Rhubarb's wording) and as the cue writers take them.
vox::exporting::RhubarbExportOptions Checked(const LipsyncOptions& o) {
  vox::exporting::ExportSettings settings;
  settings.extended_shapes = o.extended_shapes;
  settings.dat_frame_rate = o.dat_frame_rate;
  settings.dat_use_preston_blair = o.dat_use_preston_blair;
  return vox::exporting::RhubarbOptions(Parse(o), settings);
}

// The registry's format for options.format ("rhubarb-tsv", ...), its options checked.
std::shared_ptr<const Exporter> CueExporter(const LipsyncOptions& o) {
  Checked(o);
  return FindExporter("rhubarb-" + vox::ToLower(o.format));
}

}  // namespace

void CheckLipsyncOptions(const LipsyncOptions& options) {
  detail::Guard([&] { CueExporter(options); });
}

std::vector<Motion::MouthCue> LipsyncCues(const Motion& motion, const LipsyncOptions& options) {
  return detail::Guard([&] {
    std::vector<Motion::MouthCue> out;
    for (const vox::controls::MouthCue& c : vox::exporting::RhubarbCues(
             motion.impl().animation, motion.impl().Controls(vox::controls::kMouth).shapes, Checked(options)))
      out.push_back({c.start, c.end, vox::controls::MouthShapeLetter(c.shape)});
    return out;
  });
}

void WriteLipsync(const Motion& motion, const std::string& sound_file, const LipsyncOptions& options,
                  std::ostream& out) {
  detail::Guard([&] { return CueExporter(options); })->WriteStream(motion, Context(sound_file, options), out);
}

void WriteLipsyncFile(const Motion& motion, const std::string& sound_file, const LipsyncOptions& options,
                      const std::string& path) {
  detail::Guard([&] { return CueExporter(options); })->Write(motion, Context(sound_file, options), path);
}

struct LipsyncEvents::Impl {
  vox::exporting::RhubarbEventWriter writer;
};

namespace {

// Rhubarb's level names, in its order, compared as its EnumConverter does (case-insensitively).
std::optional<vox::exporting::RhubarbLogLevel> ParseLevel(const std::string& name) {
  using L = vox::exporting::RhubarbLogLevel;
  static constexpr std::pair<const char*, L> kLevels[] = {{"trace", L::kTrace}, {"debug", L::kDebug},
                                                          {"info", L::kInfo},   {"warn", L::kWarn},
                                                          {"error", L::kError}, {"fatal", L::kFatal}};
  for (const auto& [n, l] : kLevels)
    if (vox::ToLower(name) == n) return l;
  return std::nullopt;
}

}  // namespace

LipsyncEvents::LipsyncEvents(std::ostream& out) : impl_(std::make_unique<Impl>(Impl{vox::exporting::RhubarbEventWriter(out)})) {}
LipsyncEvents::LipsyncEvents(std::ostream& out, const std::string& console_level)
    : impl_(detail::Guard([&] {
        const auto level = ParseLevel(console_level);
        if (!level)
          vox::Fail("{} is not a valid Level value (use Trace, Debug, Info, Warn, Error or Fatal).", console_level);
        return std::make_unique<Impl>(Impl{vox::exporting::RhubarbEventWriter(out, *level)});
      })) {}
LipsyncEvents::~LipsyncEvents() = default;
void LipsyncEvents::Start(const std::string& input_file) { impl_->writer.Start(input_file); }
void LipsyncEvents::Progress(double fraction) { impl_->writer.Progress(fraction); }
void LipsyncEvents::Success() { impl_->writer.Success(); }
void LipsyncEvents::Failure(const std::string& reason) { impl_->writer.Failure(reason); }
void LipsyncEvents::Log(const std::string& level, const std::string& message) {
  impl_->writer.Log(ParseLevel(level).value_or(vox::exporting::RhubarbLogLevel::kError), message);
}

}  // namespace voxface
