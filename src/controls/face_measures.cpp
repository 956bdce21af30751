#include "controls/face_measures.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace vox::controls {

const std::vector<std::string>& MeasureNames() {
  static const std::vector<std::string> names = {
      "open",        "width",        "jaw",          "upper_lip_l", "upper_lip_r", "lower_lip_l",
      "lower_lip_r", "upper_roll",   "lower_roll",   "corner_up_l", "corner_up_r", "corner_out_l",
      "corner_out_r", "mouth_shift", "jaw_shift",    "brow_inner",  "brow_l",      "brow_r",
      "brow_outer_l", "brow_outer_r", "eye_open_l",  "eye_open_r",  "nose_l",      "nose_r"};
  return names;
}

namespace {

// A named point pair (from, to) and the weight of its difference.
struct Pair {
  const char* from;
  const char* to;
};

}  // namespace

FaceMeasurer::FaceMeasurer(const std::vector<std::string>& names, const Eigen::RowVectorXd& rest)
    : terms_(kMeasureCount), available_(kMeasureCount, false) {
  if (rest.size() != 2 * static_cast<Eigen::Index>(names.size()))
    Fail("face measures: rest face has {} values for {} points", rest.size(), names.size());
  auto index = [&](const std::string& n) {
    const auto it = std::find(names.begin(), names.end(), n);
    return it == names.end() ? -1 : static_cast<int>(it - names.begin());
  };
  auto at = [&](int i) { return Eigen::Vector2d(rest(2 * i), rest(2 * i + 1)); };
  const int el = index("eye_l_outer"), er = index("eye_r_outer");
  if (el >= 0 && er >= 0) {
    const Eigen::Vector2d across = at(er) - at(el);
    iod_ = across.norm();
    if (!(iod_ > 0)) Fail("face measures: the rest face has both eye corners at one place");
    lateral_ = across / iod_;
  } else {
    // Without eye corners: the image's axes and the rest face's width as the unit. The
    // calibrated controls are ratios of measures, so only the raw measures' unit changes.
    double lo = INFINITY, hi = -INFINITY;
    for (Eigen::Index i = 0; i < rest.size(); i += 2) {
      lo = std::min(lo, rest(i));
      hi = std::max(hi, rest(i));
    }
    iod_ = hi > lo ? hi - lo : 1.0;
    lateral_ = Eigen::Vector2d(1, 0);
  }
  down_ = Eigen::Vector2d(-lateral_.y(), lateral_.x());  // image y grows downward

  // A measure is the mean of its pairs' differences along one axis; the first list whose
  // points all exist is used (inner lips before outer, for the 26-point template).
  auto define = [&](Measure m, bool lateral, std::initializer_list<std::initializer_list<Pair>> choices) {
    for (const auto& pairs : choices) {
      std::vector<Term> terms;
      for (const Pair& p : pairs) {
        const int a = index(p.from), b = index(p.to);
        if (a < 0 || b < 0) break;
        terms.push_back({a, b, 1.0 / static_cast<double>(pairs.size()), lateral});
      }
      if (terms.size() == pairs.size()) {
        terms_[static_cast<int>(m)] = std::move(terms);
        available_[static_cast<int>(m)] = true;
        return;
      }
    }
  };
  const bool kLat = true, kDown = false;
  define(Measure::kOpen, kDown,
         {{{"lip_inner_upper_l", "lip_inner_lower_l"}, {"lip_inner_upper_mid", "lip_inner_lower_mid"},
           {"lip_inner_upper_r", "lip_inner_lower_r"}},
          {{"lip_upper_mid", "lip_lower_mid"}}});
  define(Measure::kWidth, kLat, {{{"mouth_l", "mouth_r"}}});
  define(Measure::kJaw, kDown, {{{"nose_tip", "chin"}}});
  define(Measure::kUpperLipL, kDown, {{{"nose_base_l", "lip_upper_l"}}, {{"nose_tip", "lip_upper_mid"}}});
  define(Measure::kUpperLipR, kDown, {{{"nose_base_r", "lip_upper_r"}}, {{"nose_tip", "lip_upper_mid"}}});
  define(Measure::kLowerLipL, kDown, {{{"lip_lower_l", "chin"}}, {{"lip_lower_mid", "chin"}}});
  define(Measure::kLowerLipR, kDown, {{{"lip_lower_r", "chin"}}, {{"lip_lower_mid", "chin"}}});
  define(Measure::kUpperRoll, kDown, {{{"lip_upper_mid", "lip_inner_upper_mid"}}});
  define(Measure::kLowerRoll, kDown, {{{"lip_inner_lower_mid", "lip_lower_mid"}}});
  // Corner relative to the centre between the middle of the upper and the lower lip.
  define(Measure::kCornerUpL, kDown, {{{"mouth_l", "lip_upper_mid"}, {"mouth_l", "lip_lower_mid"}}});
  define(Measure::kCornerUpR, kDown, {{{"mouth_r", "lip_upper_mid"}, {"mouth_r", "lip_lower_mid"}}});
  define(Measure::kCornerOutL, kLat, {{{"mouth_l", "lip_upper_mid"}, {"mouth_l", "lip_lower_mid"}}});
  define(Measure::kCornerOutR, kLat, {{{"lip_upper_mid", "mouth_r"}, {"lip_lower_mid", "mouth_r"}}});
  define(Measure::kMouthShift, kLat, {{{"nose_tip", "lip_upper_mid"}, {"nose_tip", "lip_lower_mid"}}});
  define(Measure::kJawShift, kLat, {{{"nose_tip", "chin"}}});
  define(Measure::kBrowInner, kDown, {{{"brow_l_inner", "eye_l_inner"}, {"brow_r_inner", "eye_r_inner"}}});
  define(Measure::kBrowL, kDown,
         {{{"brow_l_outer", "eye_l_outer"}, {"brow_l_mid", "eye_l_upper_outer"}, {"brow_l_inner", "eye_l_inner"}}});
  define(Measure::kBrowR, kDown,
         {{{"brow_r_outer", "eye_r_outer"}, {"brow_r_mid", "eye_r_upper_outer"}, {"brow_r_inner", "eye_r_inner"}}});
  define(Measure::kBrowOuterL, kDown, {{{"brow_l_outer", "eye_l_outer"}}});
  define(Measure::kBrowOuterR, kDown, {{{"brow_r_outer", "eye_r_outer"}}});
  define(Measure::kEyeOpenL, kDown,
         {{{"eye_l_upper_outer", "eye_l_lower_outer"}, {"eye_l_upper_inner", "eye_l_lower_inner"}}});
  define(Measure::kEyeOpenR, kDown,
         {{{"eye_r_upper_outer", "eye_r_lower_outer"}, {"eye_r_upper_inner", "eye_r_lower_inner"}}});
  define(Measure::kNoseL, kDown, {{{"eye_l_inner", "nose_base_l"}}});
  define(Measure::kNoseR, kDown, {{{"eye_r_inner", "nose_base_r"}}});
}

Eigen::MatrixXd FaceMeasurer::Compute(const Eigen::MatrixXd& points) const {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(points.rows(), kMeasureCount);
  for (int m = 0; m < kMeasureCount; ++m)
    for (const Term& t : terms_[static_cast<std::size_t>(m)]) {
      const Eigen::Vector2d& axis = t.lateral ? lateral_ : down_;
      for (Eigen::Index f = 0; f < points.rows(); ++f) {
        const double dx = points(f, 2 * t.b) - points(f, 2 * t.a);
        const double dy = points(f, 2 * t.b + 1) - points(f, 2 * t.a + 1);
        out(f, m) += t.weight * (axis.x() * dx + axis.y() * dy) / iod_;
      }
    }
  return out;
}

}  // namespace vox::controls
