// Helpers shared by the track tests.
#include "track/track_test_util.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace vox::track::testing {

PointErrors Errors(const Tracks& tr, const std::vector<std::vector<cv::Point2d>>& truth,
                   const std::vector<int>& which, int first, int last) {
  if (last < 0) last = tr.frames();
  std::vector<int> pts = which;
  if (pts.empty())
    for (int k = 0; k < tr.points(); ++k) pts.push_back(k);
  PointErrors e;
  int n = 0;
  for (int t = first; t < last; ++t)
    for (int k : pts) {
      const double d = std::hypot(tr.x(t, k) - truth[t][k].x, tr.y(t, k) - truth[t][k].y);
      e.mean += d;
      e.max = std::max(e.max, d);
      ++n;
    }
  if (n) e.mean /= n;
  return e;
}

const TrackVideoOptions& DefaultOptions() {
  static const TrackVideoOptions o;
  return o;
}

std::string GridClip(const std::string& stem) {
  const std::filesystem::path p = std::filesystem::path(VOX_SHARED_DIR) / "data/grid-s1/video" / (stem + ".mpg");
  return std::filesystem::exists(p) ? p.string() : "";
}

std::vector<std::string> GridClips() {
  std::vector<std::string> out;
  const std::filesystem::path dir = std::filesystem::path(VOX_SHARED_DIR) / "data/grid-s1/video";
  if (!std::filesystem::is_directory(dir)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".mpg") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace vox::track::testing
