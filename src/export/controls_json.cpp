#include "export/controls_files.h"

#include <iterator>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/fixed_format.h"

namespace vox::exporting {
namespace {

std::string NameList(const std::vector<std::string>& names) {
  return nlohmann::json(names).dump();
}

void Check(const controls::Controls& c) {
  const Eigen::Index t = c.opening.size();
  if (c.blendshapes.rows() != t || c.visemes.rows() != t || c.action_unit_values.rows() != t ||
      c.voiced.size() != t || static_cast<Eigen::Index>(c.shapes.size()) != t)
    Fail("controls: the per-frame tables disagree on the frame count");
  if (!c.blendshapes.allFinite() || !c.visemes.allFinite() || !c.action_unit_values.allFinite() ||
      !c.opening.allFinite() || !c.voiced.allFinite())
    Fail("controls hold NaN or Inf");
}

// Four decimals: 1e-4 is below any visible change of a weight in [0, 1].
void Row(std::string& out, const Eigen::MatrixXd& m, int t) {
  out += '[';
  for (Eigen::Index k = 0; k < m.cols(); ++k) {
    if (k) out += ", ";
    AppendFixed(out, m(t, k) + 0.0, 4);  // "{:.4f}", faster (core/fixed_format.h)
  }
  out += ']';
}

}  // namespace

std::string ControlNamesJson(const controls::Controls& c) {
  return fmt::format("\"viseme_names\": {}, \"blendshape_names\": {}, \"undriven_blendshapes\": {}, "
                     "\"action_unit_names\": {}",
                     NameList(controls::VisemeNames()), NameList(controls::ArkitNames()), NameList(c.undriven), NameList(c.action_units));
}

std::string MouthCuesJson(const controls::Controls& c) {
  std::string out = "\"mouth_cues\": [";
  auto it = std::back_inserter(out);
  for (std::size_t i = 0; i < c.cues.size(); ++i)
    fmt::format_to(it, "{}{{\"start\": {:.2f}, \"end\": {:.2f}, \"value\": \"{}\"}}", i ? ", " : "",
                   c.cues[i].start, c.cues[i].end, controls::MouthShapeLetter(c.cues[i].shape));
  return out + "]";
}

std::string FrameControlsJson(const controls::Controls& c, int t) {
  std::string out = fmt::format("\"mouth_shape\": \"{}\", \"opening\": {:.4f}, \"voiced\": {:.4f}, \"visemes\": ",
                                controls::MouthShapeLetter(c.shapes[static_cast<std::size_t>(t)]), c.opening(t), c.voiced(t));
  Row(out, c.visemes, t);
  out += ", \"blendshapes\": ";
  Row(out, c.blendshapes, t);
  out += ", \"action_units\": ";
  Row(out, c.action_unit_values, t);
  return out;
}

namespace {

// The controls JSON block by block: the names with the first block, its frames, the cues last
// (timed over every frame's shape).
class ControlsJsonWriter final : public FrameWriter {
 public:
  ControlsJsonWriter(double fps, std::ostream& out) : fps_(fps), out_(out) {}
  void Block(const ExportRequest& r, std::int64_t first) override { Rows(r.controls(controls::kAllControls), first); }
  void Finish(const ExportRequest& end) override { End(end.controls(controls::kMouth)); }
  void Rows(const controls::Controls& c, std::int64_t first) {
    Check(c);
    std::string buf;
    if (first == 0) buf = fmt::format("{{\"fps\": {}, {},\n\"frames\": [", fps_, ControlNamesJson(c));
    auto it = std::back_inserter(buf);
    for (int k = 0; k < c.opening.size(); ++k) {
      const std::int64_t t = first + k;
      fmt::format_to(it, "{}\n{{\"frame\": {}, \"time\": {:.6f}, {}}}", t ? "," : "", t, static_cast<double>(t) / fps_,
                     FrameControlsJson(c, k));
      if (buf.size() > (1 << 16)) {
        out_ << buf;
        buf.clear();
      }
    }
    out_ << buf;
  }
  void End(const controls::Controls& c) { out_ << "\n],\n" << MouthCuesJson(c) << "}\n"; }

 private:
  double fps_;
  std::ostream& out_;
};

// "controls-json": every control alone (`-o x.controls.json`).
class ControlsJsonFormat final : public BlockFormat {
 public:
  std::string name() const override { return "controls-json"; }
  std::vector<std::string> extensions() const override { return {".controls.json"}; }
  Needs needs() const override { return {.controls = controls::kAllControls}; }
  std::unique_ptr<FrameWriter> Open(const ExportRequest& head, std::int64_t, std::ostream& out) const override {
    return std::make_unique<ControlsJsonWriter>(head.animation->frame_rate.value(), out);
  }
};

}  // namespace

void WriteControlsJson(const controls::Controls& c, double fps, std::ostream& out) {
  ControlsJsonWriter w(fps, out);
  w.Rows(c, 0);
  w.End(c);
}

std::shared_ptr<const Format> MakeControlsJsonFormat() { return std::make_shared<ControlsJsonFormat>(); }

}  // namespace vox::exporting
