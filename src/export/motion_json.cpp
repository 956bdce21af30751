#include "export/motion_files.h"

#include <iterator>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "export/controls_files.h"

namespace vox::exporting {
namespace {

// A name as a JSON string literal (quotes and escapes by nlohmann).
std::string Quoted(const std::string& s) { return nlohmann::json(s).dump(); }

}  // namespace

void CheckMotion(const runtime::Animation& a) {
  const auto t = static_cast<std::size_t>(a.points.rows());
  if (a.points.cols() != 2 * static_cast<Eigen::Index>(a.point_names.size()) ||
      a.states.size() != t || static_cast<std::size_t>(a.confidence.size()) != t)
    Fail("motion: {} frames of {} coordinates, {} states, {} confidences and {} point names "
         "disagree", a.points.rows(), a.points.cols(), a.states.size(), a.confidence.size(),
         a.point_names.size());
  if (!a.points.allFinite() || !a.confidence.allFinite()) Fail("motion holds NaN or Inf");
}

void WriteMotionJson(const runtime::Animation& a, std::ostream& out, const controls::Controls* c) {
  CheckMotion(a);
  if (c != nullptr && c->opening.size() != a.frames())
    Fail("motion: {} frames of controls for {} frames of points", c->opening.size(), a.frames());
  std::string buf;
  auto it = std::back_inserter(buf);
  fmt::format_to(it, "{{\"fps\": {}, \"point_names\": [", static_cast<double>(a.frame_rate.num) / a.frame_rate.den);
  for (std::size_t p = 0; p < a.point_names.size(); ++p)
    fmt::format_to(it, "{}{}", p ? ", " : "", Quoted(a.point_names[p]));
  buf += "],\n";
  if (c != nullptr) fmt::format_to(it, "{},\n{},\n", exporting::ControlNamesJson(*c), exporting::MouthCuesJson(*c));
  buf += "\"frames\": [";
  std::vector<std::string> keys;
  for (const std::string& n : a.point_names) keys.push_back(Quoted(n));
  for (int t = 0; t < a.frames(); ++t) {
    fmt::format_to(it, "{}\n{{\"frame\": {}, \"time\": {:.6f}, \"state\": {}, \"confidence\": {:.6g}, "
                   "\"points\": {{", t ? "," : "", t, a.time(t), a.states[static_cast<std::size_t>(t)],
                   a.confidence(t));
    for (std::size_t p = 0; p < keys.size(); ++p) {
      const auto col = static_cast<Eigen::Index>(2 * p);
      fmt::format_to(it, "{}{}: [{:.3f}, {:.3f}]", p ? ", " : "", keys[p], a.points(t, col),
                     a.points(t, col + 1));
    }
    buf += '}';
    if (c != nullptr) fmt::format_to(it, ", \"controls\": {{{}}}", exporting::FrameControlsJson(*c, t));
    buf += '}';
    if (buf.size() > (1 << 16)) {
      out << buf;
      buf.clear();
    }
  }
  buf += "\n]}\n";
  out << buf;
}

namespace {

// "json": the points with every control (controls/controls.h), `voxface animate -o x.json`.
class MotionJsonFormat final : public Format {
 public:
  std::string name() const override { return "json"; }
  std::vector<std::string> extensions() const override { return {".json"}; }
  Needs needs() const override { return {.controls = controls::kAllControls}; }
  void Write(const ExportRequest& r, const std::filesystem::path& path) const override {
    CheckMotion(*r.animation);
    AtomicFile file(path);
    Stream(r, file.stream());
    file.Commit();
  }
  void Stream(const ExportRequest& r, std::ostream& out) const override {
    WriteMotionJson(*r.animation, out, &r.controls(controls::kAllControls));
  }
};

}  // namespace

std::shared_ptr<const Format> MakeMotionJsonFormat() { return std::make_shared<MotionJsonFormat>(); }

}  // namespace vox::exporting
