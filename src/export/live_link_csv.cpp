#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "export/controls_files.h"

namespace vox::exporting {

std::string LiveLinkTimecode(int t, double fps) {
  const double time = t / fps;
  const auto whole = static_cast<long long>(std::floor(time + 1e-9));
  const double frame = (time - static_cast<double>(whole)) * fps;
  const auto ff = static_cast<long long>(std::floor(frame + 1e-6));
  const auto sub = static_cast<long long>(std::lround((frame - static_cast<double>(ff)) * 1000)) % 1000;
  return fmt::format("{:02d}:{:02d}:{:02d}:{:02d}.{:03d}", whole / 3600, whole / 60 % 60, whole % 60, ff, sub);
}

void WriteLiveLinkCsv(const controls::Controls& c, double fps, std::ostream& out) {
  // Only the blendshapes are read (and computed for it): the other controls may be absent.
  if (c.blendshapes.cols() != static_cast<Eigen::Index>(controls::ArkitNames().size()))
    Fail("controls: {} blendshape columns for {} ARKit names", c.blendshapes.cols(), controls::ArkitNames().size());
  if (!c.blendshapes.allFinite()) Fail("controls hold NaN or Inf");
  static const char* const kRotations[] = {"HeadYaw",     "HeadPitch",    "HeadRoll",      "LeftEyeYaw", "LeftEyePitch",
                                           "LeftEyeRoll", "RightEyeYaw",  "RightEyePitch", "RightEyeRoll"};
  std::string buf = "Timecode,BlendShapeCount";
  for (const std::string& n : controls::ArkitNames()) {
    buf += ',';
    buf += controls::LiveLinkName(n);
  }
  for (const char* r : kRotations) {
    buf += ',';
    buf += r;
  }
  buf += '\n';
  auto it = std::back_inserter(buf);
  const int count = static_cast<int>(controls::ArkitNames().size() + std::size(kRotations));  // 61, as the app writes
  for (int t = 0; t < c.blendshapes.rows(); ++t) {
    fmt::format_to(it, "{},{}", LiveLinkTimecode(t, fps), count);
    for (Eigen::Index k = 0; k < c.blendshapes.cols(); ++k) fmt::format_to(it, ",{:.6f}", c.blendshapes(t, k) + 0.0);
    for (std::size_t r = 0; r < std::size(kRotations); ++r) buf += ",0.000000";
    buf += '\n';
    if (buf.size() > (1 << 16)) {
      out << buf;
      buf.clear();
    }
  }
  out << buf;
}

namespace {

// "controls-csv": the ARKit blendshapes in Live Link Face's layout (`-o x.controls.csv`), which
// Unreal's importer and Blender add-ons read; only the blendshapes are computed for it.
class LiveLinkCsvFormat final : public Format {
 public:
  std::string name() const override { return "controls-csv"; }
  std::vector<std::string> extensions() const override { return {".controls.csv"}; }
  Needs needs() const override { return {.controls = controls::kBlendshapes}; }
  void Write(const ExportRequest& r, const std::filesystem::path& path) const override {
    AtomicFile file(path);
    Stream(r, file.stream());
    file.Commit();
  }
  void Stream(const ExportRequest& r, std::ostream& out) const override {
    WriteLiveLinkCsv(r.controls(controls::kBlendshapes), r.animation->frame_rate.value(), out);
  }
};

}  // namespace

std::shared_ptr<const Format> MakeLiveLinkCsvFormat() { return std::make_shared<LiveLinkCsvFormat>(); }

}  // namespace vox::exporting
