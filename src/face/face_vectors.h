// Face vectors for the facial HMM: registered point tracks (T x 2P, columns [x_0, y_0, x_1, ...])
// -> PCA coefficients y_t -> observations [y_t, y_t - y_{t-1}] (T x 2K), TR-98-20 eq. 3 and
// glossary.h. Several clips are kept apart, so a velocity never spans a cut between clips.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "face/pca.h"

namespace vox::face {

// Stacks [y, dy] for one clip (T x K -> T x 2K) with dy_t = y_t - y_{t-1}. Frame 0 has no
// predecessor: its velocity is 0, a placeholder. glossary.h: the HMM scores frame 0 with the
// position marginal only, so the value never reaches a likelihood; 0 (rather than a forward
// difference) keeps the stacked matrix a pure function of frames 0..t at every t.
Eigen::MatrixXd StackVelocities(const Eigen::MatrixXd& positions);

// Index of `name` in `names`, or -1.
int FindPoint(const std::vector<std::string>& names, const std::string& name);

class FaceSpace {
 public:
  // Fits the PCA on every frame of every clip pooled. `point_names` orders the P points of
  // each T x 2P clip (the tracker's template order); names must be unique.
  static FaceSpace Fit(const std::vector<Eigen::MatrixXd>& clips,
                       std::vector<std::string> point_names, const PcaOptions& options);
  // Rebuilds from stored parts; pca.dim() must be 2 * point_names.size().
  static FaceSpace FromParts(std::vector<std::string> point_names, Pca pca);

  // One clip's points (T x 2P) -> PCA positions y (T x K).
  Eigen::MatrixXd Positions(const Eigen::MatrixXd& points) const;
  // Each clip -> its HMM observation matrix [y, dy] (T x 2K), velocities within the clip only.
  std::vector<Eigen::MatrixXd> Observations(const std::vector<Eigen::MatrixXd>& clips) const;
  // PCA positions (T x K, e.g. a synthesised trajectory) -> points (T x 2P).
  Eigen::MatrixXd ToPoints(const Eigen::MatrixXd& positions) const;
  // The mean face as one row of 2P coordinates: the rest face that Err is measured against
  // (algorithms.md §6) and the neutral face of the action-unit basis.
  const Eigen::RowVectorXd& mean_face() const { return pca_.mean(); }

  const std::vector<std::string>& point_names() const { return names_; }
  const Pca& pca() const { return pca_; }
  int points() const { return static_cast<int>(names_.size()); }
  int components() const { return pca_.components(); }

 private:
  void CheckClip(const Eigen::MatrixXd& points, const std::string& what) const;

  std::vector<std::string> names_;
  Pca pca_;
};

}  // namespace vox::face
