#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "core/error.h"
#include "core/fixed_format.h"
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

namespace {

constexpr const char* kRotations[] = {"HeadYaw",     "HeadPitch",    "HeadRoll",      "LeftEyeYaw", "LeftEyePitch",
                                      "LeftEyeRoll", "RightEyeYaw",  "RightEyePitch", "RightEyeRoll"};

// Only the blendshapes are read (and computed for it): the other controls may be absent.
void CheckBlendshapes(const controls::Controls& c) {
  if (c.blendshapes.cols() != static_cast<Eigen::Index>(controls::ArkitNames().size()))
    Fail("controls: {} blendshape columns for {} ARKit names", c.blendshapes.cols(), controls::ArkitNames().size());
  if (!c.blendshapes.allFinite()) Fail("controls hold NaN or Inf");
}

// Live Link Face's CSV block by block: the header, then each block's rows.
class LiveLinkCsvWriter final : public FrameWriter {
 public:
  LiveLinkCsvWriter(double fps, std::ostream& out) : fps_(fps), out_(out) {
    std::string header = "Timecode,BlendShapeCount";
    for (const std::string& n : controls::ArkitNames()) {
      header += ',';
      header += controls::LiveLinkName(n);
    }
    for (const char* r : kRotations) {
      header += ',';
      header += r;
    }
    out_ << header << '\n';
  }
  void Block(const ExportRequest& r, std::int64_t first) override { Rows(r.controls(controls::kBlendshapes), first); }
  void Finish(const ExportRequest&) override {}
  void Rows(const controls::Controls& c, std::int64_t first) {
    CheckBlendshapes(c);
    std::string buf;
    auto it = std::back_inserter(buf);
    const int count = static_cast<int>(controls::ArkitNames().size() + std::size(kRotations));  // 61, as the app writes
    for (int k = 0; k < c.blendshapes.rows(); ++k) {
      fmt::format_to(it, "{},{}", LiveLinkTimecode(static_cast<int>(first + k), fps_), count);
      for (Eigen::Index j = 0; j < c.blendshapes.cols(); ++j) {
        buf += ',';
        AppendFixed(buf, c.blendshapes(k, j) + 0.0, 6);  // "{:.6f}", faster (core/fixed_format.h)
      }
      for (std::size_t r = 0; r < std::size(kRotations); ++r) buf += ",0.000000";
      buf += '\n';
      if (buf.size() > (1 << 16)) {
        out_ << buf;
        buf.clear();
      }
    }
    out_ << buf;
  }

 private:
  double fps_;
  std::ostream& out_;
};

// "controls-csv": the ARKit blendshapes in Live Link Face's layout (`-o x.controls.csv`), which
// Unreal's importer and Blender add-ons read; only the blendshapes are computed for it.
class LiveLinkCsvFormat final : public BlockFormat {
 public:
  std::string name() const override { return "controls-csv"; }
  std::vector<std::string> extensions() const override { return {".controls.csv"}; }
  Needs needs() const override { return {.controls = controls::kBlendshapes}; }
  std::unique_ptr<FrameWriter> Open(const ExportRequest& head, std::int64_t, std::ostream& out) const override {
    return std::make_unique<LiveLinkCsvWriter>(head.animation->frame_rate.value(), out);
  }
};

}  // namespace

void WriteLiveLinkCsv(const controls::Controls& c, double fps, std::ostream& out) {
  CheckBlendshapes(c);  // before the header, so a bad table writes nothing
  LiveLinkCsvWriter(fps, out).Rows(c, 0);
}

std::shared_ptr<const Format> MakeLiveLinkCsvFormat() { return std::make_shared<LiveLinkCsvFormat>(); }

}  // namespace vox::exporting
