// The `--init points.json` file of the mesh tracker (src/track/face_init.*): point name ->
// [x, y] on frame 0. With two or more points given the template is placed by a similarity fitted
// to them, which must give finite points; with fewer the tracker falls back on face detection,
// which reads the image, not the file, so it is not run here.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include <opencv2/core.hpp>

#include "fuzz_util.h"
#include "track/mesh/face_init.h"
#include "track/face_template.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return vox::fuzz::Run([&] {
    const vox::track::FaceTemplate& face = vox::track::DefaultFaceTemplate();
    const auto given = vox::track::ParseInitPoints(vox::fuzz::AsText(data, size), "fuzz-init.json", face);
    int count = 0;
    for (const auto& p : given) count += p.has_value();
    if (count < 2) return;
    const auto points = vox::track::PlaceInitPoints(given, cv::Mat(), face, {});
    for (const cv::Point2d& p : points)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
        std::fprintf(stderr, "fuzz: finite init points place the template at NaN or Inf\n");
        std::abort();
      }
  });
}
