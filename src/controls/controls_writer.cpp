#include "controls/controls_writer.h"

#include <cmath>
#include <iterator>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"

namespace vox::controls {
namespace {

std::string NameList(const std::vector<std::string>& names) {
  return nlohmann::json(names).dump();
}

void Check(const Controls& c) {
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

std::string ControlNamesJson(const Controls& c) {
  return fmt::format("\"viseme_names\": {}, \"blendshape_names\": {}, \"undriven_blendshapes\": {}, "
                     "\"action_unit_names\": {}",
                     NameList(VisemeNames()), NameList(ArkitNames()), NameList(c.undriven), NameList(c.action_units));
}

std::string MouthCuesJson(const Controls& c) {
  std::string out = "\"mouth_cues\": [";
  auto it = std::back_inserter(out);
  for (std::size_t i = 0; i < c.cues.size(); ++i)
    fmt::format_to(it, "{}{{\"start\": {:.2f}, \"end\": {:.2f}, \"value\": \"{}\"}}", i ? ", " : "",
                   c.cues[i].start, c.cues[i].end, MouthShapeLetter(c.cues[i].shape));
  return out + "]";
}

std::string FrameControlsJson(const Controls& c, int t) {
  std::string out = fmt::format("\"mouth_shape\": \"{}\", \"opening\": {:.4f}, \"voiced\": {:.4f}, \"visemes\": ",
                                MouthShapeLetter(c.shapes[static_cast<std::size_t>(t)]), c.opening(t), c.voiced(t));
  Row(out, c.visemes, t);
  out += ", \"blendshapes\": ";
  Row(out, c.blendshapes, t);
  out += ", \"action_units\": ";
  Row(out, c.action_unit_values, t);
  return out;
}

void WriteControlsJson(const Controls& c, double fps, std::ostream& out) {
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

std::string LiveLinkTimecode(int t, double fps) {
  const double time = t / fps;
  const auto whole = static_cast<long long>(std::floor(time + 1e-9));
  const double frame = (time - static_cast<double>(whole)) * fps;
  const auto ff = static_cast<long long>(std::floor(frame + 1e-6));
  const auto sub = static_cast<long long>(std::lround((frame - static_cast<double>(ff)) * 1000)) % 1000;
  return fmt::format("{:02d}:{:02d}:{:02d}:{:02d}.{:03d}", whole / 3600, whole / 60 % 60, whole % 60, ff, sub);
}

void WriteLiveLinkCsv(const Controls& c, double fps, std::ostream& out) {
  Check(c);
  static const char* const kRotations[] = {"HeadYaw",     "HeadPitch",    "HeadRoll",      "LeftEyeYaw", "LeftEyePitch",
                                           "LeftEyeRoll", "RightEyeYaw",  "RightEyePitch", "RightEyeRoll"};
  std::string buf = "Timecode,BlendShapeCount";
  for (const std::string& n : ArkitNames()) {
    buf += ',';
    buf += LiveLinkName(n);
  }
  for (const char* r : kRotations) {
    buf += ',';
    buf += r;
  }
  buf += '\n';
  auto it = std::back_inserter(buf);
  const int count = static_cast<int>(ArkitNames().size() + std::size(kRotations));  // 61, as the app writes
  for (int t = 0; t < c.opening.size(); ++t) {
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

}  // namespace vox::controls
