// The `ridge` baseline: frame-wise ridge regression from audio features with +-k frames of
// context to face vectors. It has no dynamics and no hidden state, so it shows what TR-98-20's
// HMM + trajectory solve (eq. 3) add over a direct, instantaneous audio -> face map.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace vox::eval {

struct RidgeOptions {
  // Context half-widths tried by cross-validation. Speech-to-lip lag and co-articulation span
  // ~100-270 ms (TR-98-20 §3.1: context carried ~4 frames either way); at 30 fps k = 8 is
  // +-267 ms, and 0 lets the data say that no context is needed.
  std::vector<int> contexts = {0, 1, 2, 4, 6, 8};
  // Penalty per frame (features standardised, so the scale is data-size- and unit-free): a log
  // grid from almost unregularised (1e-4) to almost the mean face (1e3).
  std::vector<double> lambdas = {1e-4, 1e-3, 1e-2, 1e-1, 1, 10, 100, 1000};
  // Leave-clips-out folds; clip i goes to fold i mod folds, so there is no randomness and frames
  // of one clip (strongly correlated) never sit on both sides of a split. 5 is the usual
  // bias/variance compromise; fewer clips than folds gives leave-one-clip-out.
  int folds = 5;

  void Validate() const;  // throws vox::Error
};

// One (k, lambda) candidate's cross-validated error: mean squared error per frame and output
// dimension over all held-out frames.
struct RidgeCandidate {
  int context;
  double lambda;
  double cv_mse;
};

class RidgeModel {
 public:
  // Fits on clips of audio features (T_i x F) and face vectors (T_i x D, same T_i per clip):
  // picks (k, lambda) with the lowest cross-validated error (ties go to the smaller k, then the
  // larger lambda: the simpler model), then refits on all clips. Needs >= 2 clips unless the
  // grid has a single candidate. Throws vox::Error on mismatched shapes or NaN/Inf.
  static RidgeModel Fit(const std::vector<Eigen::MatrixXd>& features,
                        const std::vector<Eigen::MatrixXd>& targets, const RidgeOptions& options);
  // Fits one fixed (k, lambda) on all clips, no cross-validation.
  static RidgeModel FitFixed(const std::vector<Eigen::MatrixXd>& features,
                             const std::vector<Eigen::MatrixXd>& targets, int context,
                             double lambda);

  // One clip's features (T x F) -> face vectors (T x D); edge frames replicated for context.
  Eigen::MatrixXd Predict(const Eigen::MatrixXd& features) const;

  int context() const { return context_; }
  double lambda() const { return lambda_; }
  // Every candidate tried by Fit, in grid order (empty after FitFixed).
  const std::vector<RidgeCandidate>& candidates() const { return candidates_; }
  const Eigen::MatrixXd& weights() const { return weights_; }  // F(2k+1) x D, standardised inputs
  const Eigen::RowVectorXd& intercept() const { return intercept_; }

 private:
  int context_ = 0;
  double lambda_ = 0;
  Eigen::RowVectorXd feature_mean_, feature_scale_;
  Eigen::MatrixXd weights_;
  Eigen::RowVectorXd intercept_;
  std::vector<RidgeCandidate> candidates_;
};

// [f_{t-k}, ..., f_t, ..., f_{t+k}] per row (T x F(2k+1)), indices clamped to the clip (edge
// frames replicated) so every frame has a full window without inventing zeros.
Eigen::MatrixXd StackContext(const Eigen::MatrixXd& features, int context);

}  // namespace vox::eval
