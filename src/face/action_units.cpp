#include "face/action_units.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <Eigen/QR>

#include "core/error.h"
#include "core/numeric.h"
#include "face/face_vectors.h"

namespace vox::face {

ActionUnitBasis::ActionUnitBasis() = default;
ActionUnitBasis::ActionUnitBasis(const ActionUnitBasis&) = default;
ActionUnitBasis::ActionUnitBasis(ActionUnitBasis&&) noexcept = default;
ActionUnitBasis& ActionUnitBasis::operator=(const ActionUnitBasis&) = default;
ActionUnitBasis& ActionUnitBasis::operator=(ActionUnitBasis&&) noexcept = default;
ActionUnitBasis::~ActionUnitBasis() = default;

ActionUnitOptions::ActionUnitOptions() = default;
ActionUnitOptions::ActionUnitOptions(const ActionUnitOptions&) = default;
ActionUnitOptions::ActionUnitOptions(ActionUnitOptions&&) noexcept = default;
ActionUnitOptions& ActionUnitOptions::operator=(const ActionUnitOptions&) = default;
ActionUnitOptions& ActionUnitOptions::operator=(ActionUnitOptions&&) noexcept = default;
ActionUnitOptions::~ActionUnitOptions() = default;

namespace {

// One point's motion per unit activation, in IOD units. `out` is away from the face's midline
// (its sign flips between the _l and _r point of a pair), `down` is towards the chin.
struct Move {
  const char* point;
  double out;
  double down;
};
struct Unit {
  const char* name;
  std::vector<Move> moves;
};

// A pair "brow_%_inner" expands to brow_l_inner and brow_r_inner. Points a point set lacks (the
// inner lips in the 26-point template) are skipped, so one table serves both point sets.
std::vector<Move> Pair(const char* pattern, double out, double down) { return {{pattern, out, down}}; }

// Magnitudes: one activation is a clearly visible but ordinary expression, ~0.1 IOD (a few
// millimetres) at the unit's main point, less at the points it drags along. Directions follow
// the FACS descriptions of each unit's appearance change, seen from the front.
const std::vector<Unit>& Table() {
  static const std::vector<Unit> table = [] {
    auto cat = [](std::initializer_list<std::vector<Move>> parts) {
      std::vector<Move> all;
      for (const auto& p : parts) all.insert(all.end(), p.begin(), p.end());
      return all;
    };
    return std::vector<Unit>{
        {"AU1", cat({Pair("brow_%_inner", 0, -0.10), Pair("brow_%_mid", 0, -0.04)})},
        {"AU2", cat({Pair("brow_%_outer", 0, -0.10), Pair("brow_%_mid", 0, -0.05)})},
        {"AU4", cat({Pair("brow_%_inner", -0.04, 0.06), Pair("brow_%_mid", -0.02, 0.05),
                     Pair("brow_%_outer", 0, 0.03)})},
        {"AU10", cat({{{"lip_upper_mid", 0, -0.08}, {"lip_inner_upper_mid", 0, -0.07}, {"nose_tip", 0, -0.01}},
                      Pair("mouth_%", 0, -0.03)})},
        {"AU12", cat({Pair("mouth_%", 0.07, -0.05), Pair("lip_inner_%", 0.06, -0.04)})},
        {"AU15", cat({Pair("mouth_%", -0.01, 0.08), Pair("lip_inner_%", -0.01, 0.06)})},
        {"AU18", cat({Pair("mouth_%", -0.08, 0), Pair("lip_inner_%", -0.07, 0), {{"lip_upper_mid", 0, 0.01}},
                      {{"lip_lower_mid", 0, -0.01}}})},
        {"AU20", cat({Pair("mouth_%", 0.08, 0.02), Pair("lip_inner_%", 0.07, 0.02)})},
        // Lips part: the gap opens at the inner lips (62 / 66 of a 68-point set) more than the outer
        // mid-points move, since the lips also roll apart.
        {"AU25", cat({{{"lip_upper_mid", 0, -0.02}, {"lip_lower_mid", 0, 0.06}, {"lip_inner_upper_mid", 0, -0.03},
                       {"lip_inner_lower_mid", 0, 0.08}}})},
        {"AU26", cat({{{"chin", 0, 0.10}, {"lip_lower_mid", 0, 0.08}, {"lip_inner_lower_mid", 0, 0.08}},
                      Pair("mouth_%", 0, 0.03)})},
        {"AU27", cat({{{"chin", 0, 0.14}, {"lip_lower_mid", 0, 0.12}, {"lip_upper_mid", 0, -0.02},
                       {"lip_inner_lower_mid", 0, 0.12}, {"lip_inner_upper_mid", 0, -0.02}},
                      Pair("mouth_%", -0.03, 0.05)})},
    };
  }();
  return table;
}

}  // namespace

const std::vector<std::string>& KnownActionUnits() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& u : Table()) n.emplace_back(u.name);
    return n;
  }();
  return names;
}

void ActionUnitOptions::Validate() const {
  std::set<std::string> seen;
  for (const auto& u : units) {
    const auto& known = KnownActionUnits();
    if (std::find(known.begin(), known.end(), u) == known.end())
      FailOption("action units: unknown unit '{}'", u);
    if (!seen.insert(u).second) FailOption("action units: unit '{}' listed twice", u);
  }
}

ActionUnitBasis ActionUnitBasis::Build(const std::vector<std::string>& point_names,
                                       const Eigen::RowVectorXd& neutral,
                                       const ActionUnitOptions& options) {
  options.Validate();
  const auto p = static_cast<Eigen::Index>(point_names.size());
  if (neutral.size() != 2 * p)
    Fail("action units: neutral face has {} coordinates, {} points need {}", neutral.size(), p, 2 * p);
  RequireFinite(neutral, "action units: neutral face");
  const int le = FindPoint(point_names, options.left_eye);
  const int re = FindPoint(point_names, options.right_eye);
  if (le < 0 || re < 0)
    Fail("action units: template lacks '{}' or '{}' needed for the inter-ocular distance",
         options.left_eye, options.right_eye);
  const Eigen::Vector2d eye_l(neutral(2 * le), neutral(2 * le + 1));
  const Eigen::Vector2d eye_r(neutral(2 * re), neutral(2 * re + 1));
  ActionUnitBasis b;
  b.iod_px_ = (eye_r - eye_l).norm();
  if (!(b.iod_px_ > 0)) Fail("action units: neutral face has both eye corners at one place");
  // Face axes in image coordinates (x right, y down): u from the _l eye to the _r eye, so the _l
  // side's outward is -u; v is u turned a quarter towards +y, i.e. down the face.
  const Eigen::Vector2d u = (eye_r - eye_l) / b.iod_px_;
  const Eigen::Vector2d v(-u.y(), u.x());

  b.units_ = options.units.empty() ? KnownActionUnits() : options.units;
  b.neutral_ = neutral;
  b.basis_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(b.units_.size()), 2 * p);
  for (std::size_t r = 0; r < b.units_.size(); ++r) {
    const Unit& unit = *std::find_if(Table().begin(), Table().end(),
                                     [&](const Unit& t) { return b.units_[r] == t.name; });
    for (const Move& m : unit.moves) {
      std::string name = m.point;
      const auto pct = name.find('%');
      for (int side : pct == std::string::npos ? std::vector<int>{0} : std::vector<int>{-1, 1}) {
        if (side != 0) name[pct] = side < 0 ? 'l' : 'r';
        const int i = FindPoint(point_names, name);
        if (i < 0) continue;  // template without this point: zero displacement there
        const Eigen::Vector2d d = b.iod_px_ * (side * m.out * u + m.down * v);
        b.basis_(static_cast<Eigen::Index>(r), 2 * i) += d.x();
        b.basis_(static_cast<Eigen::Index>(r), 2 * i + 1) += d.y();
      }
    }
  }
  // Minimum-norm least squares through a complete orthogonal decomposition of basis^T.
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(b.basis_.transpose());
  cod.setThreshold(1e-10);
  b.rank_ = static_cast<int>(cod.rank());
  b.solver_ = cod.pseudoInverse().transpose();
  return b;
}

Eigen::MatrixXd ActionUnitBasis::FitDisplacements(const Eigen::MatrixXd& displacements) const {
  if (displacements.cols() != basis_.cols())
    Fail("action units: frames have {} columns, the basis {}", displacements.cols(), basis_.cols());
  RequireFinite(displacements, "action units: face motion");
  return displacements * solver_;
}

Eigen::MatrixXd ActionUnitBasis::Fit(const Eigen::MatrixXd& points) const {
  if (points.cols() != basis_.cols())
    Fail("action units: frames have {} columns, the basis {}", points.cols(), basis_.cols());
  return FitDisplacements(points.rowwise() - neutral_);
}

Eigen::MatrixXd ActionUnitBasis::Reconstruct(const Eigen::MatrixXd& activations) const {
  if (activations.cols() != basis_.rows())
    Fail("action units: activations have {} columns, the basis has {} units", activations.cols(),
         basis_.rows());
  RequireFinite(activations, "action units: activations");
  return (activations * basis_).rowwise() + neutral_;
}

}  // namespace vox::face
