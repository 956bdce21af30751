// The 68 iBUG point names (face/ibug68_names.h).
#include "face/ibug68_names.h"

namespace vox::face {

const std::vector<std::string>& Ibug68Names() {
  static const std::vector<std::string> names = {
      // 0-16: face contour, image-left ear -> chin -> image-right ear. 4 / 12 sit at the mouth's
      // height, where the template's jaw points are.
      "contour_0", "contour_1", "contour_2", "contour_3", "jaw_l", "contour_5", "contour_6", "contour_7",
      "chin", "contour_9", "contour_10", "contour_11", "jaw_r", "contour_13", "contour_14", "contour_15",
      "contour_16",
      // 17-26: brows, outer to inner on the left, inner to outer on the right.
      "brow_l_outer", "brow_l_mid_outer", "brow_l_mid", "brow_l_mid_inner", "brow_l_inner", "brow_r_inner",
      "brow_r_mid_inner", "brow_r_mid", "brow_r_mid_outer", "brow_r_outer",
      // 27-35: nose bridge top to tip, then the base left to right.
      "nose_bridge_top", "nose_bridge_upper", "nose_bridge_lower", "nose_tip", "nose_base_l", "nostril_l",
      "nose_base_mid", "nostril_r", "nose_base_r",
      // 36-47: eyes, clockwise on screen from the left eye's outer corner / right eye's inner one.
      "eye_l_outer", "eye_l_upper_outer", "eye_l_upper_inner", "eye_l_inner", "eye_l_lower_inner",
      "eye_l_lower_outer", "eye_r_inner", "eye_r_upper_inner", "eye_r_upper_outer", "eye_r_outer",
      "eye_r_lower_outer", "eye_r_lower_inner",
      // 48-59: outer lip contour clockwise from the left corner.
      "mouth_l", "lip_upper_l_side", "lip_upper_l", "lip_upper_mid", "lip_upper_r", "lip_upper_r_side",
      "mouth_r", "lip_lower_r_side", "lip_lower_r", "lip_lower_mid", "lip_lower_l", "lip_lower_l_side",
      // 60-67: inner lip contour clockwise from the left inner corner.
      "lip_inner_l", "lip_inner_upper_l", "lip_inner_upper_mid", "lip_inner_upper_r", "lip_inner_r",
      "lip_inner_lower_r", "lip_inner_lower_mid", "lip_inner_lower_l"};
  return names;
}

}  // namespace vox::face
