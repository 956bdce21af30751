// Placing the template on frame 0: automatically from OpenCV cascades (face, then eyes inside
// it) refined on the image (the dark lip line for the mouth), or from the user's points.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "track/face_template.h"

namespace vox::track {

struct InitOptions {
  // Folder holding the cascade XML files; empty searches the opencv-data install locations
  // (/usr/share/opencv4/haarcascades and lbpcascades, /usr/share/opencv/..., /usr/local/...).
  std::string cascade_dir;
  // Smallest face searched, as a fraction of the shorter image side: GRID and webcam faces fill
  // 30-60% of it; 0.2 skips background false positives.
  double min_face_fraction = 0.2;
  // Refine the mouth points on the dark line between the lips (image rows), since cascades
  // locate the mouth to only ~10% of the face height.
  bool refine_mouth = true;
  // Move the chin onto the chin's lower contour (and the jaw points half as far): the face
  // cascade's box stops near the chin crease, so the template alone puts the chin too high.
  bool refine_chin = true;
  // Frames searched for a face when frame 0 has none: one second (25 frames) covers a damaged
  // or blank opening, like GRID brwg8p's grey first frames before its second I-frame.
  int search_frames = 25;
};

// Finds the largest frontal face in `gray` (8-bit) and returns the template's points on it.
// Throws vox::Error suggesting --init when no face is found or opencv-data is missing.
std::vector<cv::Point2d> DetectFacePoints(const cv::Mat& gray, const FaceTemplate& face,
                                          const InitOptions& options);

// User-given points: `json` maps point name -> [x, y] (pixels on frame 0). Names not given are
// filled from the template fitted (similarity) to the given ones; with fewer than two given,
// from DetectFacePoints. Unknown names and malformed entries are errors naming the file.
std::vector<cv::Point2d> PointsFromJson(const std::filesystem::path& json, const cv::Mat& gray,
                                        const FaceTemplate& face, const InitOptions& options);

// PointsFromJson's two halves, for text already in memory (`source` names it in errors). Parse:
// the given points by template index, nullopt where the file gives none. Place: the full set
// from them, as PointsFromJson describes; `given` has one entry per template point.
std::vector<std::optional<cv::Point2d>> ParseInitPoints(std::string_view text, const std::string& source,
                                                        const FaceTemplate& face);
std::vector<cv::Point2d> PlaceInitPoints(const std::vector<std::optional<cv::Point2d>>& given,
                                         const cv::Mat& gray, const FaceTemplate& face,
                                         const InitOptions& options);

// Where a cascade file is, or a vox::Error saying opencv-data is missing.
std::string FindCascade(const std::string& file, const InitOptions& options);
// Throws (FindCascade's message) unless the cascades face detection needs are there: checked
// before the frames are searched, so a wrong --cascades is not reported as "no face found".
void CheckCascades(const InitOptions& options);

}  // namespace vox::track
