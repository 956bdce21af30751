#include "export/controls_files.h"

#include <iterator>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"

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
  auto it = std::back_inserter(out);
  out += '[';
  for (Eigen::Index k = 0; k < m.cols(); ++k) fmt::format_to(it, "{}{:.4f}", k ? ", " : "", m(t, k) + 0.0);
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

void WriteControlsJson(const controls::Controls& c, double fps, std::ostream& out) {
  Check(c);
  std::string buf = fmt::format("{{\"fps\": {}, {},\n{},\n\"frames\": [", fps, ControlNamesJson(c), MouthCuesJson(c));
  auto it = std::back_inserter(buf);
  for (int t = 0; t < c.opening.size(); ++t) {
    fmt::format_to(it, "{}\n{{\"frame\": {}, \"time\": {:.6f}, {}}}", t ? "," : "", t, t / fps,
                   FrameControlsJson(c, t));
    if (buf.size() > (1 << 16)) {
      out << buf;
      buf.clear();
    }
  }
  out << buf << "\n]}\n";
}

namespace {

// "controls-json": every control alone (`-o x.controls.json`).
class ControlsJsonFormat final : public Format {
 public:
  std::string name() const override { return "controls-json"; }
  std::vector<std::string> extensions() const override { return {".controls.json"}; }
  Needs needs() const override { return {.controls = controls::kAllControls}; }
  void Write(const ExportRequest& r, const std::filesystem::path& path) const override {
    AtomicFile file(path);
    Stream(r, file.stream());
    file.Commit();
  }
  void Stream(const ExportRequest& r, std::ostream& out) const override {
    WriteControlsJson(r.controls(controls::kAllControls), r.animation->frame_rate.value(), out);
  }
};

}  // namespace

std::shared_ptr<const Format> MakeControlsJsonFormat() { return std::make_shared<ControlsJsonFormat>(); }

}  // namespace vox::exporting
