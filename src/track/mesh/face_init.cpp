// Automatic and user initialisation of the face template on frame 0.
#include "track/mesh/face_init.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "track/registration.h"

namespace vox::track {

std::string FindCascade(const std::string& file, const InitOptions& o) {
  std::vector<std::filesystem::path> dirs;
  if (!o.cascade_dir.empty()) {
    dirs.push_back(o.cascade_dir);
  } else {
    for (const char* root : {"/usr/share/opencv4", "/usr/share/opencv", "/usr/local/share/opencv4"})
      for (const char* sub : {"haarcascades", "lbpcascades"}) dirs.push_back(std::filesystem::path(root) / sub);
  }
  for (const auto& d : dirs)
    if (std::filesystem::exists(d / file)) return (d / file).string();
  if (!o.cascade_dir.empty())
    Fail("cascade {} not found in {} (--cascades){}", file, o.cascade_dir,
         std::filesystem::is_directory(o.cascade_dir) ? "" : ": no such folder");
  Fail("cascade {} not found in /usr/share/opencv4/haarcascades: install opencv-data, or give the face points "
       "with --init points.json",
       file);
}

void CheckCascades(const InitOptions& o) {
  for (const char* file : {"haarcascade_frontalface_default.xml", "haarcascade_eye.xml"}) FindCascade(file, o);
}

namespace {

// The largest |x| or |y| an --init point may have, in pixels (see ParseInitPoints).
constexpr double kMaxInitCoordinate = 1e6;

std::vector<cv::Rect> Detect(const std::string& file, const cv::Mat& img, cv::Size min_size,
                             const InitOptions& o, int neighbours) {
  cv::CascadeClassifier c;
  const std::string path = FindCascade(file, o);
  if (!c.load(path)) Fail("{}: cannot load cascade", path);
  std::vector<cv::Rect> found;
  c.detectMultiScale(img, found, 1.1, neighbours, 0, min_size);
  return found;
}

// Moves the mouth points onto the darkest row between the lips and the corners to where that
// dark line ends; any estimate outside a plausible range keeps the template's value. `blur` is
// the equalised frame smoothed 5x5 (shared with RefineChin).
void RefineMouth(const cv::Mat& blur, const FaceTemplate& face, double box_h, std::vector<cv::Point2d>* pts) {
  auto& p = *pts;
  const int ml = face.Find("mouth_l"), mr = face.Find("mouth_r");
  const cv::Point2d c = 0.5 * (p[ml] + p[mr]);
  const double half = 0.5 * std::abs(p[mr].x - p[ml].x);
  const int x0 = static_cast<int>(c.x - 0.5 * half), x1 = static_cast<int>(c.x + 0.5 * half);
  // The nostrils are the other dark row nearby: when the template sits high (a short face box),
  // c.y - 0.07 h reaches them, so the search starts a tenth of the face below them (the
  // philtrum is about twice that on adult faces) and keeps its 0.14 h height.
  const double nostrils = std::max(p[face.Find("nostril_l")].y, p[face.Find("nostril_r")].y);
  const int y0 = static_cast<int>(std::max(c.y - 0.07 * box_h, nostrils + 0.1 * box_h));
  const int y1 = static_cast<int>(std::max(c.y + 0.07 * box_h, y0 + 0.14 * box_h));
  if (x0 < 1 || y0 < 1 || x1 >= blur.cols - 1 || y1 >= blur.rows - 1 || x1 - x0 < 4) return;
  int best_y = -1;
  double best = 1e9;
  for (int y = y0; y <= y1; ++y) {
    const double m = cv::mean(blur(cv::Rect(x0, y, x1 - x0, 1)))[0];
    if (m < best) best = m, best_y = y;
  }
  const double dy = best_y - c.y;
  for (const char* n : {"mouth_l", "mouth_r", "lip_upper_mid", "lip_lower_mid", "lip_upper_l",
                        "lip_upper_r", "lip_lower_l", "lip_lower_r"})
    p[face.Find(n)].y += dy;
  // Corners: walk out along the line until it is as bright as the skin just above the lip.
  const double skin = cv::mean(blur(cv::Rect(x0, std::max(0, y0 - static_cast<int>(0.05 * box_h)), x1 - x0, 2)))[0];
  const double thresh = best + 0.5 * (skin - best);
  const auto row = blur.ptr<uchar>(best_y);
  auto walk = [&](int step) {
    int x = static_cast<int>(c.x);
    while (x > 0 && x < blur.cols - 1 && std::abs(x - c.x) < 1.4 * half && row[x] < thresh) x += step;
    return x;
  };
  const double l = walk(-1), r = walk(+1);
  if (std::abs(c.x - l) > 0.7 * half && std::abs(c.x - l) < 1.35 * half) p[ml].x = l;
  if (std::abs(r - c.x) > 0.7 * half && std::abs(r - c.x) < 1.35 * half) p[mr].x = r;
  p[ml].y = p[mr].y = best_y;
}

// Moves the chin onto the chin's lower contour: the strongest bright-above/dark-below edge on
// the mouth's centre line between 0.14 and 0.33 face heights below the lower lip (the skin of
// the chin over its own shadow or the neck). The cascade's box ends near the chin crease, so
// the template's guess sits too high on most faces. The jaw points follow half-way down.
void RefineChin(const cv::Mat& blur, const FaceTemplate& face, double box_h, std::vector<cv::Point2d>* pts) {
  auto& p = *pts;
  const int lo = face.Find("lip_lower_mid"), chin = face.Find("chin");
  const int ml = face.Find("mouth_l"), mr = face.Find("mouth_r");
  const double half = 0.5 * std::abs(p[mr].x - p[ml].x);
  const int x0 = static_cast<int>(p[lo].x - 0.3 * half), x1 = static_cast<int>(p[lo].x + 0.3 * half);
  const int d = std::max(2, static_cast<int>(0.02 * box_h));
  const int y0 = static_cast<int>(p[lo].y + 0.14 * box_h);
  const int y1 = std::min(static_cast<int>(p[lo].y + 0.33 * box_h), blur.rows - 1 - d);
  if (x0 < 0 || x1 >= blur.cols || x1 - x0 < 2 || y0 - d < 0 || y1 < y0) return;
  auto row_mean = [&](int y) { return cv::mean(blur(cv::Rect(x0, y, x1 - x0, 1)))[0]; };
  int best_y = -1;
  double best = 0;
  for (int y = y0; y <= y1; ++y) {
    const double edge = row_mean(y - d) - row_mean(y + d);
    if (edge > best) best = edge, best_y = y;
  }
  LogDebug("track init: chin contour {:.1f} gray levels at y {}", best, best_y);
  if (best_y < 0 || best < 12) return;  // no clear contour (beard, low contrast): keep the template
  const double old_chin = p[chin].y;
  p[chin].y = best_y;
  for (const char* n : {"jaw_l", "jaw_r"}) {
    cv::Point2d& j = p[face.Find(n)];
    j.y += 0.5 * (best_y - old_chin);
  }
}

}  // namespace

std::vector<cv::Point2d> DetectFacePoints(const cv::Mat& gray, const FaceTemplate& face,
                                          const InitOptions& o) {
  VOX_ASSERT(gray.type() == CV_8UC1);
  cv::Mat eq;
  cv::equalizeHist(gray, eq);
  const int side = static_cast<int>(o.min_face_fraction * std::min(gray.cols, gray.rows));
  std::vector<cv::Rect> faces = Detect("haarcascade_frontalface_default.xml", eq, {side, side}, o, 5);
  if (faces.empty()) faces = Detect("lbpcascade_frontalface_improved.xml", eq, {side, side}, o, 3);
  if (faces.empty())
    Fail("no face found on frame 0 (OpenCV frontal-face cascade); give the points with --init points.json");
  const cv::Rect box = *std::max_element(faces.begin(), faces.end(),
                                         [](const cv::Rect& a, const cv::Rect& b) { return a.area() < b.area(); });
  std::vector<cv::Point2d> pts = face.Place(box);
  // Eyes: the cascade's box centres, one per half of the upper face, define a similarity
  // from the template's eye centres (mid-corner) to the image.
  const cv::Rect upper(box.x, box.y + box.height / 5, box.width, box.height * 2 / 5);
  const int eye_side = std::max(8, box.width / 8);
  std::vector<cv::Rect> eyes = Detect("haarcascade_eye.xml", eq(upper), {eye_side, eye_side}, o, 3);
  const cv::Point2d tl = 0.5 * (pts[face.Find("eye_l_outer")] + pts[face.Find("eye_l_inner")]);
  const cv::Point2d tr = 0.5 * (pts[face.Find("eye_r_outer")] + pts[face.Find("eye_r_inner")]);
  std::optional<cv::Point2d> el, er;
  for (const cv::Rect& e : eyes) {
    const cv::Point2d c(upper.x + e.x + 0.5 * e.width, upper.y + e.y + 0.5 * e.height);
    const double lim = 0.12 * box.width;  // a detection this far from the template is another feature
    if (cv::norm(c - tl) < lim && (!el || cv::norm(c - tl) < cv::norm(*el - tl))) el = c;
    if (cv::norm(c - tr) < lim && (!er || cv::norm(c - tr) < cv::norm(*er - tr))) er = c;
  }
  if (el && er) {
    const Similarity s = FitSimilarity({tl, tr}, {*el, *er}, {1.0, 1.0}, Similarity{});
    for (cv::Point2d& p : pts) p = s.Apply(p);
  }
  LogDebug("track init: face {}x{} at ({}, {}), eyes {}", box.width, box.height, box.x, box.y,
           el && er ? "found" : "from the face box");
  if (o.refine_mouth || o.refine_chin) {
    cv::Mat blur;
    cv::GaussianBlur(eq, blur, cv::Size(5, 5), 0);
    if (o.refine_mouth) RefineMouth(blur, face, box.height, &pts);
    if (o.refine_chin) RefineChin(blur, face, box.height, &pts);
  }
  return pts;
}

std::vector<std::optional<cv::Point2d>> ParseInitPoints(std::string_view text, const std::string& source,
                                                        const FaceTemplate& face) {
  return WithContext("reading " + source, [&] {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      Fail("not valid JSON ({})", e.what());
    }
    if (!j.is_object()) Fail("expected an object mapping point names to [x, y]");
    std::vector<std::optional<cv::Point2d>> given(face.size());
    for (const auto& [name, v] : j.items()) {
      const int k = face.Find(name);
      if (k < 0) Fail("unknown point name '{}'", name);
      if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
        Fail("point '{}' must be [x, y] in pixels", name);
      const cv::Point2d p(v[0].get<double>(), v[1].get<double>());
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) Fail("point '{}' is not finite", name);
      // No frame is a million pixels across (FFmpeg's largest is 16384); coordinates past that
      // are a mistake, and near 1e308 the template's similarity overflows to Inf.
      if (std::abs(p.x) > kMaxInitCoordinate || std::abs(p.y) > kMaxInitCoordinate)
        Fail("point '{}' is [{}, {}], outside any frame (|x| and |y| must be under {} pixels)", name,
             p.x, p.y, kMaxInitCoordinate);
      given[k] = p;
    }
    return given;
  });
}

std::vector<cv::Point2d> PlaceInitPoints(const std::vector<std::optional<cv::Point2d>>& given,
                                         const cv::Mat& gray, const FaceTemplate& face,
                                         const InitOptions& o) {
  VOX_ASSERT(static_cast<int>(given.size()) == face.size());
  std::vector<cv::Point2d> from, to;
  const std::vector<cv::Point2d> unit = face.Place({0, 0, 1, 1});
  for (int k = 0; k < face.size(); ++k)
    if (given[k]) from.push_back(unit[k]), to.push_back(*given[k]);
  std::vector<cv::Point2d> pts;
  if (from.size() >= 2) {
    const Similarity s = FitSimilarity(from, to, std::vector<double>(from.size(), 1.0), Similarity{});
    for (const cv::Point2d& u : unit) pts.push_back(s.Apply(u));
  } else {
    pts = DetectFacePoints(gray, face, o);
  }
  for (int k = 0; k < face.size(); ++k)
    if (given[k]) pts[k] = *given[k];
  return pts;
}

std::vector<cv::Point2d> PointsFromJson(const std::filesystem::path& path, const cv::Mat& gray,
                                        const FaceTemplate& face, const InitOptions& o) {
  const auto given = ParseInitPoints(ReadFile(path), path.string(), face);
  return WithContext("reading " + path.string(), [&] { return PlaceInitPoints(given, gray, face, o); });
}

}  // namespace vox::track
