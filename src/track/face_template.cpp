// Default face template. Positions are the average proportions of a frontal face inside an
// OpenCV Haar frontal-face box (eyes at ~0.39 of the box height, mouth at ~0.78, chin at the
// bottom edge), measured on GRID speaker s1 and consistent with standard face proportions.
#include "track/face_template.h"

#include "core/error.h"

namespace vox::track {

int FaceTemplate::Find(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (points[i].name == name) return i;
  return -1;
}

std::vector<cv::Point2d> FaceTemplate::Place(const cv::Rect2d& box) const {
  std::vector<cv::Point2d> out;
  out.reserve(points.size());
  for (const TemplatePoint& p : points)
    out.emplace_back(box.x + p.u * box.width, box.y + p.v * box.height);
  return out;
}

std::vector<int> FaceTemplate::StableIndices() const {
  std::vector<int> out;
  for (int i = 0; i < size(); ++i)
    if (points[i].stable) out.push_back(i);
  return out;
}

namespace {

FaceTemplate MakeDefault() {
  FaceTemplate t;
  t.points = {
      {"brow_l_outer", 0.20, 0.285, false}, {"brow_l_mid", 0.29, 0.255, false},
      {"brow_l_inner", 0.40, 0.275, false}, {"brow_r_inner", 0.60, 0.275, false},
      {"brow_r_mid", 0.71, 0.255, false},   {"brow_r_outer", 0.80, 0.285, false},
      {"eye_l_outer", 0.225, 0.39, true},   {"eye_l_inner", 0.395, 0.39, true},
      {"eye_r_inner", 0.605, 0.39, true},   {"eye_r_outer", 0.775, 0.39, true},
      {"nose_tip", 0.50, 0.60, true},       {"nostril_l", 0.445, 0.635, true},
      {"nostril_r", 0.555, 0.635, true},    {"cheek_l", 0.25, 0.60, false},
      {"cheek_r", 0.75, 0.60, false},       {"mouth_l", 0.365, 0.785, false},
      {"mouth_r", 0.635, 0.785, false},     {"lip_upper_mid", 0.50, 0.75, false},
      {"lip_lower_mid", 0.50, 0.83, false}, {"lip_upper_l", 0.43, 0.76, false},
      {"lip_upper_r", 0.57, 0.76, false},   {"lip_lower_l", 0.43, 0.82, false},
      {"lip_lower_r", 0.57, 0.82, false},   {"jaw_l", 0.21, 0.82, false},
      {"jaw_r", 0.79, 0.82, false},         {"chin", 0.50, 0.97, false},
  };
  // Neighbours on the face: each brow to its eye, eyes to the nose, nose to the mouth, the lip
  // contour as a ring with its quarter points, cheeks and jaw to the mouth corners and chin.
  const char* pairs[][2] = {
      {"brow_l_outer", "brow_l_mid"},   {"brow_l_mid", "brow_l_inner"},
      {"brow_r_inner", "brow_r_mid"},   {"brow_r_mid", "brow_r_outer"},
      {"brow_l_inner", "brow_r_inner"}, {"brow_l_outer", "eye_l_outer"},
      {"brow_l_mid", "eye_l_outer"},    {"brow_l_mid", "eye_l_inner"},
      {"brow_l_inner", "eye_l_inner"},  {"brow_r_inner", "eye_r_inner"},
      {"brow_r_mid", "eye_r_inner"},    {"brow_r_mid", "eye_r_outer"},
      {"brow_r_outer", "eye_r_outer"},  {"eye_l_outer", "eye_l_inner"},
      {"eye_l_inner", "eye_r_inner"},   {"eye_r_inner", "eye_r_outer"},
      {"eye_l_inner", "nose_tip"},      {"eye_r_inner", "nose_tip"},
      {"eye_l_inner", "nostril_l"},     {"eye_r_inner", "nostril_r"},
      {"nose_tip", "nostril_l"},        {"nose_tip", "nostril_r"},
      {"nostril_l", "nostril_r"},       {"eye_l_outer", "cheek_l"},
      {"eye_r_outer", "cheek_r"},       {"cheek_l", "nostril_l"},
      {"cheek_r", "nostril_r"},         {"cheek_l", "mouth_l"},
      {"cheek_r", "mouth_r"},           {"cheek_l", "jaw_l"},
      {"cheek_r", "jaw_r"},             {"mouth_l", "lip_upper_l"},
      {"lip_upper_l", "lip_upper_mid"}, {"lip_upper_mid", "lip_upper_r"},
      {"lip_upper_r", "mouth_r"},       {"mouth_l", "lip_lower_l"},
      {"lip_lower_l", "lip_lower_mid"}, {"lip_lower_mid", "lip_lower_r"},
      {"lip_lower_r", "mouth_r"},       {"lip_upper_l", "lip_lower_l"},
      {"lip_upper_r", "lip_lower_r"},   {"lip_upper_mid", "lip_lower_mid"},
      {"nostril_l", "lip_upper_l"},     {"nostril_r", "lip_upper_r"},
      {"nose_tip", "lip_upper_mid"},    {"nostril_l", "mouth_l"},
      {"nostril_r", "mouth_r"},         {"jaw_l", "mouth_l"},
      {"jaw_r", "mouth_r"},             {"jaw_l", "chin"},
      {"jaw_r", "chin"},                {"lip_lower_l", "chin"},
      {"lip_lower_r", "chin"},          {"lip_lower_mid", "chin"},
      {"eye_l_outer", "nostril_l"},     {"eye_r_outer", "nostril_r"},
  };
  for (const auto& pr : pairs) {
    int a = t.Find(pr[0]);
    int b = t.Find(pr[1]);
    VOX_ASSERT(a >= 0 && b >= 0 && a != b);
    t.edges.push_back({std::min(a, b), std::max(a, b)});  // braces: clang 14 lacks aggregate ()-init
  }
  return t;
}

}  // namespace

const FaceTemplate& DefaultFaceTemplate() {
  static const FaceTemplate t = MakeDefault();
  return t;
}

}  // namespace vox::track
