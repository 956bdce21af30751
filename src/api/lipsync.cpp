// voxface lip sync (include/voxface/lipsync.hpp): the motion's per-frame mouth shapes
// (controls/mouth_shapes.h) through Rhubarb's timing rules (controls/mouth_cues.h) and writers
// (controls/rhubarb_format.h).
#include "voxface/lipsync.hpp"

#include "api/api_impl.h"
#include "controls/rhubarb_format.h"
#include "core/atomic_file.h"

namespace voxface {
namespace {

struct Parsed {
  vox::controls::RhubarbExportOptions exporter;
  vox::controls::MouthCueOptions cues;
};

Parsed Parse(const LipsyncOptions& o) {
  Parsed p;
  const auto format = vox::controls::ParseRhubarbFormat(o.format);
  if (!format) vox::Fail("'{}' is not a valid ExportFormat value (use tsv, xml, json or dat).", o.format);
  p.exporter.format = *format;
  p.exporter.target_shapes = vox::controls::TargetShapeSet(o.extended_shapes);
  p.exporter.dat_frame_rate = o.dat_frame_rate;
  p.exporter.dat_use_preston_blair = o.dat_use_preston_blair;
  if (p.exporter.format == vox::controls::RhubarbFormat::kDat && !(o.dat_frame_rate >= 24 && o.dat_frame_rate <= 100))
    vox::Fail("Frame rate must be between 24 and 100 fps.");
  p.cues.target = p.exporter.target_shapes;
  return p;
}

std::vector<vox::controls::MouthCue> Cues(const Motion& motion, const Parsed& p) {
  const vox::runtime::Animation& a = motion.impl().animation;
  const double duration = a.sample_rate > 0 ? static_cast<double>(a.samples) / a.sample_rate : 0.0;
  return vox::controls::TimedCues(motion.impl().controls.shapes, a.frame_rate.value(), p.cues, duration);
}

}  // namespace

void CheckLipsyncOptions(const LipsyncOptions& options) {
  detail::Guard([&] { Parse(options); });
}

std::vector<Motion::MouthCue> LipsyncCues(const Motion& motion, const LipsyncOptions& options) {
  return detail::Guard([&] {
    std::vector<Motion::MouthCue> out;
    for (const vox::controls::MouthCue& c : Cues(motion, Parse(options)))
      out.push_back({c.start, c.end, vox::controls::MouthShapeLetter(c.shape)});
    return out;
  });
}

void WriteLipsync(const Motion& motion, const std::string& sound_file, const LipsyncOptions& options,
                  std::ostream& out) {
  detail::Guard([&] {
    const Parsed p = Parse(options);
    vox::controls::WriteRhubarb(Cues(motion, p), vox::controls::RhubarbSoundFile(sound_file), p.exporter, out);
  });
}

void WriteLipsyncFile(const Motion& motion, const std::string& sound_file, const LipsyncOptions& options,
                      const std::string& path) {
  detail::Guard([&] {
    vox::AtomicFile file(path);
    WriteLipsync(motion, sound_file, options, file.stream());
    file.Commit();
  });
}

struct LipsyncEvents::Impl {
  vox::controls::RhubarbEventWriter writer;
};

LipsyncEvents::LipsyncEvents(std::ostream& out) : impl_(std::make_unique<Impl>(Impl{vox::controls::RhubarbEventWriter(out)})) {}
LipsyncEvents::~LipsyncEvents() = default;
void LipsyncEvents::Start(const std::string& input_file) { impl_->writer.Start(input_file); }
void LipsyncEvents::Progress(double fraction) { impl_->writer.Progress(fraction); }
void LipsyncEvents::Success() { impl_->writer.Success(); }
void LipsyncEvents::Failure(const std::string& reason) { impl_->writer.Failure(reason); }
void LipsyncEvents::Log(const std::string& level, const std::string& message) {
  using L = vox::controls::RhubarbLogLevel;
  const L l = level == "Trace" ? L::kTrace
              : level == "Debug" ? L::kDebug
              : level == "Info"  ? L::kInfo
              : level == "Warn"  ? L::kWarn
              : level == "Fatal" ? L::kFatal
                                 : L::kError;
  impl_->writer.Log(l, message);
}

}  // namespace voxface
