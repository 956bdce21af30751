#include "head_test_util.h"

#include <algorithm>

#include "core/error.h"

namespace vox::head::testing {

const model::VoxfaceModel& DefaultModel() {
  static const model::VoxfaceModel m = model::LoadModel(VOX_SOURCE_DIR "/models/default.vxf");
  return m;
}

const Head& DefaultHead() {
  static const Head head = [] {
    const model::VoxfaceModel& m = DefaultModel();
    const auto& png = m.reference_png;
    const auto be32 = [&](std::size_t at) {
      return static_cast<int>((png[at] << 24) | (png[at + 1] << 16) | (png[at + 2] << 8) | png[at + 3]);
    };
    return FitHead(m.face_space.point_names(), m.reference_points, be32(16), be32(20));
  }();
  return head;
}

Eigen::RowVectorXd ReferenceFrame(const model::VoxfaceModel& m) {
  Eigen::RowVectorXd row(2 * m.reference_points.rows());
  for (Eigen::Index i = 0; i < m.reference_points.rows(); ++i) row.segment(2 * i, 2) = m.reference_points.row(i);
  return row;
}

int PointIndex(const std::string& name) {
  const auto& names = DefaultModel().face_space.point_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) Fail("no point {}", name);
  return static_cast<int>(it - names.begin());
}

}  // namespace vox::head::testing
