// Shared synthetic faces for the face tests: the tracker template's 16 named points.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace vox::face::testing {

inline std::vector<std::string> TemplateNames() {
  return {"eye_l_outer", "eye_l_inner", "eye_r_inner", "eye_r_outer", "nose_tip", "mouth_l",
          "mouth_r", "lip_upper_mid", "lip_lower_mid", "chin", "brow_l_inner", "brow_l_mid",
          "brow_l_outer", "brow_r_inner", "brow_r_mid", "brow_r_outer"};
}

// A frontal neutral face, pixels, IOD 100 (x right, y down).
inline Eigen::RowVectorXd NeutralFace() {
  Eigen::RowVectorXd f(32);
  f << 100, 100, 135, 102, 165, 102, 200, 100, 150, 140, 125, 170, 175, 170, 150, 165, 150, 178,
      150, 210, 135, 85, 118, 80, 100, 84, 165, 85, 182, 80, 200, 84;
  return f;
}

}  // namespace vox::face::testing
