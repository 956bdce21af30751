// A FACS-style action-unit basis on the tracker's named points (TR-98-20 §2.4: synthetic facial
// configurations mapped to mixtures of Facial Action Units [8]), and the minimum-squared-error
// coding of motion by AU activations that is the `action unit coding` row of TR-98-20 §3.1's table.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace vox::face {

// The units this basis knows, in basis-row order: AU1 inner brow raiser, AU2 outer brow raiser,
// AU4 brow lowerer, AU10 upper lip raiser, AU12 lip corner puller, AU15 lip corner depressor,
// AU18 lip pucker, AU20 lip stretcher, AU25 lips part, AU26 jaw drop, AU27 mouth stretch.
const std::vector<std::string>& KnownActionUnits();

struct ActionUnitOptions {
  // Empty = every known unit. A subset keeps the basis full-rank when activations must be
  // identifiable (with 16 points in 2D the 8 mouth units span only ~6 symmetric directions).
  std::vector<std::string> units;
  // Points whose distance defines one inter-ocular distance (IOD): displacements are given in
  // IOD units so that one activation means the same motion on any face size or zoom.
  std::string left_eye = "eye_l_outer";
  std::string right_eye = "eye_r_outer";

  void Validate() const;  // throws vox::Error on an unknown or repeated unit
  // Declared here and defined in action_units.cpp, so the one definition of each is libvoxface's,
  // which libvoxface_train calls instead of compiling an inline copy of its own.
  ActionUnitOptions();
  ActionUnitOptions(const ActionUnitOptions&);
  ActionUnitOptions(ActionUnitOptions&&) noexcept;
  ActionUnitOptions& operator=(const ActionUnitOptions&);
  ActionUnitOptions& operator=(ActionUnitOptions&&) noexcept;
  ~ActionUnitOptions();
};

class ActionUnitBasis {
 public:
  // `neutral` (1 x 2P) is the rest face, e.g. FaceSpace::mean_face(). Its eye corners fix the
  // IOD and the face's lateral/vertical axes (so an in-plane tilt of the neutral face tilts the
  // units with it). Points the basis does not mention get zero displacement; a unit none of
  // whose points exist is kept with a zero row (inactive) and always codes to activation 0.
  static ActionUnitBasis Build(const std::vector<std::string>& point_names,
                               const Eigen::RowVectorXd& neutral,
                               const ActionUnitOptions& options = {});

  // Registered points (T x 2P) -> activations (T x nAU): the minimum-norm least-squares
  // solution of (points - neutral) = activations * basis, i.e. minimum squared error coding.
  // Minimum norm makes the answer unique when units overlap (rank-deficient basis).
  Eigen::MatrixXd Fit(const Eigen::MatrixXd& points) const;
  // The same on displacements already relative to the neutral face.
  Eigen::MatrixXd FitDisplacements(const Eigen::MatrixXd& displacements) const;
  // Activations (T x nAU) -> points (T x 2P): neutral + activations * basis.
  Eigen::MatrixXd Reconstruct(const Eigen::MatrixXd& activations) const;

  // nAU x 2P: row u is unit u's displacement field, pixels per unit activation.
  const Eigen::MatrixXd& basis() const { return basis_; }
  const std::vector<std::string>& units() const { return units_; }
  // False for a unit whose points are all absent from the template.
  bool active(int unit) const { return basis_.row(unit).squaredNorm() > 0; }
  // Number of linearly independent units; activations are identifiable iff rank == nAU.
  int rank() const { return rank_; }
  double iod_px() const { return iod_px_; }


  // Declared here and defined in action_units.cpp, so the one definition of each is libvoxface's,
  // which libvoxface_train calls instead of compiling an inline copy of its own.
  ActionUnitBasis();
  ActionUnitBasis(const ActionUnitBasis&);
  ActionUnitBasis(ActionUnitBasis&&) noexcept;
  ActionUnitBasis& operator=(const ActionUnitBasis&);
  ActionUnitBasis& operator=(ActionUnitBasis&&) noexcept;
  ~ActionUnitBasis();
 private:
  std::vector<std::string> units_;
  Eigen::RowVectorXd neutral_;
  Eigen::MatrixXd basis_;   // nAU x 2P
  Eigen::MatrixXd solver_;  // 2P x nAU, pinv(basis^T)^T: activations = displacements * solver_
  int rank_ = 0;
  double iod_px_ = 0;
};

}  // namespace vox::face
