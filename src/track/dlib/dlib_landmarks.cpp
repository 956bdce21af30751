// dlib detector and shape predictor: loading with clear errors, detection, sub-pixel fits.
#include "track/dlib/dlib_landmarks.h"

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv/cv_image.h>

#include <chrono>
#include <fstream>
#include <future>
#include <mutex>

#include "core/error.h"
#include "core/log.h"
#include "track/dlib/dlib_subpixel_view.h"
#include "track/ibug68.h"

namespace vox::track {

void LandmarkModelOptions::Validate() const {
  if (subpixel < 1 || subpixel > 256) FailOption("dlib tracker: sub-pixel factor {} not in [1, 256]", subpixel);
  if (detector_upsample < 0 || detector_upsample > 3)
    FailOption("dlib tracker: detector upsampling {} not in [0, 3]", detector_upsample);
}

struct LandmarkModel::Impl {
  dlib::shape_predictor predictor;
  // object_detector::operator() keeps scratch state: one caller at a time.
  mutable dlib::frontal_face_detector detector;
  mutable std::mutex detector_mutex;
};

namespace {

dlib::shape_predictor LoadPredictor(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    Fail(
        "{}: dlib's 68-point face landmark model not found (install Debian's libdlib-data: "
        "apt-get install libdlib-data)",
        path.string());
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail("{}: cannot open the landmark model", path.string());
  dlib::shape_predictor sp;
  try {
    dlib::deserialize(sp, in);
  } catch (const std::exception& e) {
    Fail("{}: not a dlib shape predictor ({})", path.string(), e.what());
  }
  if (sp.num_parts() != ibug68::kPoints)
    Fail("{}: a shape predictor of {} points, not the 68-point iBUG model", path.string(), sp.num_parts());
  return sp;
}

}  // namespace

LandmarkModel::LandmarkModel(const LandmarkModelOptions& options) : options_(options), impl_(new Impl) {
  options_.Validate();
  const auto start = std::chrono::steady_clock::now();
  std::error_code ec;
  if (!std::filesystem::exists(options_.model, ec))  // before starting the detector's thread
    Fail(
        "{}: dlib's 68-point face landmark model not found (install Debian's libdlib-data: "
        "apt-get install libdlib-data)",
        options_.model.string());
  if (options_.parallel_load) {
    auto detector = std::async(std::launch::async, [] { return dlib::get_frontal_face_detector(); });
    impl_->predictor = LoadPredictor(options_.model);
    impl_->detector = detector.get();
  } else {
    impl_->predictor = LoadPredictor(options_.model);
    impl_->detector = dlib::get_frontal_face_detector();
  }
  load_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  LogDebug("track: loaded {} and the face detector in {:.2f} s", options_.model.string(), load_seconds_);
}

LandmarkModel::~LandmarkModel() = default;

std::vector<FaceBox> LandmarkModel::Detect(const cv::Mat& gray, const cv::Rect& roi_in, bool upsample) const {
  VOX_ASSERT(gray.type() == CV_8UC1);
  const cv::Rect frame(0, 0, gray.cols, gray.rows);
  const cv::Rect roi = roi_in.area() > 0 ? (roi_in & frame) : frame;
  std::vector<FaceBox> out;
  if (roi.width < 20 || roi.height < 20) return out;
  const cv::Mat view = gray(roi);
  std::vector<dlib::rect_detection> found;
  std::lock_guard<std::mutex> lock(impl_->detector_mutex);
  impl_->detector(dlib::cv_image<unsigned char>(view), found);
  int scale = 1;
  if (found.empty() && upsample && options_.detector_upsample > 0) {
    dlib::array2d<unsigned char> up;
    dlib::assign_image(up, dlib::cv_image<unsigned char>(view));
    for (int i = 0; i < options_.detector_upsample; ++i) dlib::pyramid_up(up);
    scale = 1 << options_.detector_upsample;
    impl_->detector(up, found);
  }
  for (const dlib::rect_detection& d : found) {
    const dlib::rectangle& r = d.rect;
    out.push_back(
        {cv::Rect2d(roi.x + static_cast<double>(r.left()) / scale,
                    roi.y + static_cast<double>(r.top()) / scale, static_cast<double>(r.width()) / scale,
                    static_cast<double>(r.height()) / scale),
         d.detection_confidence});
  }
  std::sort(out.begin(), out.end(), [](const FaceBox& a, const FaceBox& b) { return a.score > b.score; });
  return out;
}

void LandmarkModel::Fit(const cv::Mat& gray, const cv::Rect2d& box, std::vector<cv::Point2d>* points) const {
  VOX_ASSERT(gray.type() == CV_8UC1 && !gray.empty());
  const int f = options_.subpixel;
  const SubpixelView view{&gray, f};
  // dlib boxes are inclusive integer rectangles; in the magnified image they are 1/F px exact.
  const dlib::rectangle rect(std::lround(box.x * f), std::lround(box.y * f),
                             std::lround((box.x + box.width) * f) - 1,
                             std::lround((box.y + box.height) * f) - 1);
  const dlib::full_object_detection shape = impl_->predictor(view, rect);
  points->resize(ibug68::kPoints);
  for (int k = 0; k < ibug68::kPoints; ++k)
    (*points)[k] = {(static_cast<double>(shape.part(k).x()) + 0.5) / f - 0.5,
                    (static_cast<double>(shape.part(k).y()) + 0.5) / f - 0.5};
}

std::shared_ptr<const LandmarkModel> SharedLandmarkModel(const LandmarkModelOptions& options) {
  static std::mutex mutex;
  static std::vector<std::pair<LandmarkModelOptions, std::weak_ptr<const LandmarkModel>>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto same = [&](const LandmarkModelOptions& o) {
    return o.model == options.model && o.subpixel == options.subpixel &&
           o.detector_upsample == options.detector_upsample;
  };
  for (auto& [o, weak] : cache)
    if (same(o))
      if (auto held = weak.lock()) return held;
  auto model = std::make_shared<const LandmarkModel>(options);
  std::erase_if(cache, [](const auto& entry) { return entry.second.expired(); });
  cache.emplace_back(options, model);
  return model;
}

}  // namespace vox::track
