#include "controls/arkit.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"

namespace vox::controls {
namespace {

// A driven blendshape: its measure, direction and rest. ARKit's Left/Right are the subject's,
// our measures' _l/_r the image's (face_measures.h), so ...Left reads the _r measure.
struct Drive {
  Measure measure;
  bool grows;
  bool one_sided;  // rest at the 5th/95th percentile (closed jaw or mouth), else the median
};

const std::map<std::string, Drive>& Drives() {
  static const std::map<std::string, Drive> d = {
      {"jawOpen", {Measure::kJaw, true, true}},
      {"jawLeft", {Measure::kJawShift, true, false}},  // the subject's left is the image's right
      {"jawRight", {Measure::kJawShift, false, false}},
      {"mouthLeft", {Measure::kMouthShift, true, false}},
      {"mouthRight", {Measure::kMouthShift, false, false}},
      {"mouthSmileLeft", {Measure::kCornerUpR, true, false}},
      {"mouthSmileRight", {Measure::kCornerUpL, true, false}},
      {"mouthFrownLeft", {Measure::kCornerUpR, false, false}},
      {"mouthFrownRight", {Measure::kCornerUpL, false, false}},
      {"mouthStretchLeft", {Measure::kCornerOutR, true, false}},
      {"mouthStretchRight", {Measure::kCornerOutL, true, false}},
      {"mouthRollLower", {Measure::kLowerRoll, false, false}},
      {"mouthRollUpper", {Measure::kUpperRoll, false, false}},
      {"mouthLowerDownLeft", {Measure::kLowerLipR, false, false}},
      {"mouthLowerDownRight", {Measure::kLowerLipL, false, false}},
      {"mouthUpperUpLeft", {Measure::kUpperLipR, false, false}},
      {"mouthUpperUpRight", {Measure::kUpperLipL, false, false}},
      {"browDownLeft", {Measure::kBrowR, false, false}},
      {"browDownRight", {Measure::kBrowL, false, false}},
      {"browInnerUp", {Measure::kBrowInner, true, false}},
      {"browOuterUpLeft", {Measure::kBrowOuterR, true, false}},
      {"browOuterUpRight", {Measure::kBrowOuterL, true, false}},
      {"eyeBlinkLeft", {Measure::kEyeOpenR, false, false}},
      {"eyeBlinkRight", {Measure::kEyeOpenL, false, false}},
      {"eyeWideLeft", {Measure::kEyeOpenR, true, false}},
      {"eyeWideRight", {Measure::kEyeOpenL, true, false}},
      {"noseSneerLeft", {Measure::kNoseR, false, false}},
      {"noseSneerRight", {Measure::kNoseL, false, false}},
  };
  return d;
}

// Defined on two measures (below): mouthClose, mouthFunnel, mouthPucker.
bool Composite(const std::string& n) { return n == "mouthClose" || n == "mouthFunnel" || n == "mouthPucker"; }

}  // namespace

const std::vector<std::string>& ArkitNames() {
  static const std::vector<std::string> names = {
      "eyeBlinkLeft",     "eyeLookDownLeft",    "eyeLookInLeft",       "eyeLookOutLeft",     "eyeLookUpLeft",
      "eyeSquintLeft",    "eyeWideLeft",        "eyeBlinkRight",       "eyeLookDownRight",   "eyeLookInRight",
      "eyeLookOutRight",  "eyeLookUpRight",     "eyeSquintRight",      "eyeWideRight",       "jawForward",
      "jawRight",         "jawLeft",            "jawOpen",             "mouthClose",         "mouthFunnel",
      "mouthPucker",      "mouthRight",         "mouthLeft",           "mouthSmileLeft",     "mouthSmileRight",
      "mouthFrownLeft",   "mouthFrownRight",    "mouthDimpleLeft",     "mouthDimpleRight",   "mouthStretchLeft",
      "mouthStretchRight", "mouthRollLower",    "mouthRollUpper",      "mouthShrugLower",    "mouthShrugUpper",
      "mouthPressLeft",   "mouthPressRight",    "mouthLowerDownLeft",  "mouthLowerDownRight", "mouthUpperUpLeft",
      "mouthUpperUpRight", "browDownLeft",      "browDownRight",       "browInnerUp",        "browOuterUpLeft",
      "browOuterUpRight", "cheekPuff",          "cheekSquintLeft",     "cheekSquintRight",   "noseSneerLeft",
      "noseSneerRight",   "tongueOut"};
  return names;
}

std::string LiveLinkName(const std::string& n) {
  std::string out = n;
  if (!out.empty()) out[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[0])));
  return out;
}

std::vector<std::string> UndrivenArkit(const FaceMeasurer& measurer) {
  std::vector<std::string> out;
  for (const std::string& n : ArkitNames()) {
    const auto it = Drives().find(n);
    const bool driven = it != Drives().end()   ? measurer.available(it->second.measure)
                        : Composite(n)         ? measurer.available(Measure::kOpen) && measurer.available(Measure::kWidth)
                                               : false;
    if (!driven) out.push_back(n);
  }
  return out;
}

double Calibrated(double value, const Calibration& c, Measure m, bool grows, bool one_sided) {
  const double rest = c.At(m, one_sided ? (grows ? 5 : 95) : 50);
  const double far = c.At(m, grows ? 99 : 1);
  const double span = grows ? far - rest : rest - far;
  // A measure the training data never moved (span ~0) drives nothing rather than noise.
  if (!(span > 1e-6)) return 0;
  const double v = (grows ? value - rest : rest - value) / span;
  return std::clamp(v, 0.0, 1.0);
}

Eigen::MatrixXd ArkitBlendshapes(const Eigen::MatrixXd& measures, const Calibration& c, const FaceMeasurer& fm) {
  const std::vector<std::string>& names = ArkitNames();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(measures.rows(), static_cast<Eigen::Index>(names.size()));
  const bool mouth = fm.available(Measure::kOpen) && fm.available(Measure::kWidth);
  for (Eigen::Index f = 0; f < measures.rows(); ++f) {
    auto measure = [&](Measure m) { return measures(f, static_cast<int>(m)); };
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto it = Drives().find(names[i]);
      if (it == Drives().end() || !fm.available(it->second.measure)) continue;
      const Drive& d = it->second;
      out(f, static_cast<Eigen::Index>(i)) = Calibrated(measure(d.measure), c, d.measure, d.grows, d.one_sided);
    }
    if (!mouth) continue;
    // mouthClose: ARKit's "lips closed while the jaw is open" = the jaw's opening the lips do
    // not follow. Funnel and pucker share the rounding (width below its median): funnel with
    // the lips apart, pucker with them together.
    const double jaw = Calibrated(measure(Measure::kJaw), c, Measure::kJaw, true, true);
    const double open = Calibrated(measure(Measure::kOpen), c, Measure::kOpen, true, true);
    const double round = Calibrated(measure(Measure::kWidth), c, Measure::kWidth, false, false);
    const double apart = std::clamp(2 * open, 0.0, 1.0);
    auto set = [&](const char* n, double v) {
      const auto at = std::find(names.begin(), names.end(), n) - names.begin();
      out(f, at) = std::clamp(v, 0.0, 1.0);
    };
    if (fm.available(Measure::kJaw)) set("mouthClose", jaw - open);
    set("mouthFunnel", round * apart);
    set("mouthPucker", round * (1 - apart));
  }
  return out;
}

}  // namespace vox::controls
