#include "synth/vocal_hmm.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "hmm/forward_backward.h"
#include "hmm/gaussian.h"
#include "hmm/viterbi.h"

namespace vox::synth {

VocalRemapResult::VocalRemapResult() = default;
VocalRemapResult::VocalRemapResult(const VocalRemapResult&) = default;
VocalRemapResult::VocalRemapResult(VocalRemapResult&&) noexcept = default;
VocalRemapResult& VocalRemapResult::operator=(const VocalRemapResult&) = default;
VocalRemapResult& VocalRemapResult::operator=(VocalRemapResult&&) noexcept = default;
VocalRemapResult::~VocalRemapResult() = default;

RemapMode ParseRemapMode(const std::string& name) {
  if (name == "hard") return RemapMode::kHard;
  if (name == "soft") return RemapMode::kSoft;
  Fail("remap '{}' must be 'hard' or 'soft'", name);
}

const char* RemapModeName(RemapMode mode) { return mode == RemapMode::kHard ? "hard" : "soft"; }

void VocalRemapOptions::Validate() const {
  if (!(variance_floor > 0) || !std::isfinite(variance_floor))
    FailOption("vocal remap variance floor {} must be positive", variance_floor);
  if (!(min_occupancy > 0) || !std::isfinite(min_occupancy))
    FailOption("vocal remap minimum occupancy {} must be positive", min_occupancy);
}

namespace {

void CheckClips(const hmm::GaussianHmm& facial, const std::vector<Eigen::MatrixXd>& face,
                const std::vector<Eigen::MatrixXd>& audio,
                const std::vector<std::string>& names) {
  const auto name = [&](std::size_t c) {
    return c < names.size() ? names[c] : fmt::format("clip {}", c);
  };
  if (face.empty()) Fail("vocal remap: no training clips");
  if (face.size() != audio.size())
    Fail("vocal remap: {} facial clips but {} audio clips", face.size(), audio.size());
  if (!names.empty() && names.size() != face.size())
    Fail("vocal remap: {} clip names for {} clips", names.size(), face.size());
  for (std::size_t c = 0; c < face.size(); ++c) {
    if (face[c].rows() == 0) Fail("{}: no frames", name(c));
    if (face[c].cols() != facial.Dims())
      Fail("{}: facial observations have {} columns, the facial HMM {}", name(c), face[c].cols(),
           facial.Dims());
    if (audio[c].rows() != face[c].rows())
      Fail("{}: {} video frames but {} audio feature frames", name(c), face[c].rows(),
           audio[c].rows());
    if (audio[c].cols() != audio[0].cols() || audio[c].cols() == 0)
      Fail("{}: {} audio feature columns, the first clip has {}", name(c), audio[c].cols(),
           audio[0].cols());
    if (!face[c].allFinite()) Fail("{}: facial observations hold NaN or Inf", name(c));
    if (!audio[c].allFinite()) Fail("{}: audio features hold NaN or Inf", name(c));
  }
}

}  // namespace

VocalRemapResult RemapVocalHmm(const hmm::GaussianHmm& facial,
                               const std::vector<Eigen::MatrixXd>& face,
                               const std::vector<Eigen::MatrixXd>& audio,
                               const VocalRemapOptions& options,
                               const std::vector<std::string>& clip_names, const Collective& ranks) {
  options.Validate();
  WithContext("vocal remap: facial HMM", [&] { facial.Validate(); });
  CheckClips(facial, face, audio, clip_names);
  const int n = facial.States();
  const Eigen::Index da = audio[0].cols();

  // Global per-feature statistics: the fit runs on standardised features so that one relative
  // floor suits cepstra and log energies alike.
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(da), sq = Eigen::VectorXd::Zero(da);
  double frames = 0;
  for (const Eigen::MatrixXd& a : audio) {
    mean += a.colwise().sum().transpose();
    frames += static_cast<double>(a.rows());
  }
  mean /= frames;
  for (const Eigen::MatrixXd& a : audio)
    sq += (a.rowwise() - mean.transpose()).colwise().squaredNorm().transpose();
  Eigen::VectorXd scale = (sq / frames).cwiseSqrt();
  for (Eigen::Index d = 0; d < da; ++d)
    if (!(scale(d) > 1e-12 * std::max(1.0, std::abs(mean(d))))) scale(d) = 1.0;  // constant column
  const Eigen::RowVectorXd inv_scale = scale.cwiseInverse().transpose();

  std::vector<Eigen::MatrixXd> z(audio.size()), weights(audio.size()), ones(audio.size());
  const hmm::EmissionModel emissions(facial);
  Eigen::MatrixXd log_b, scratch;
  hmm::ViterbiPath path;
  hmm::ViterbiScratch viterbi_scratch;
  hmm::Posteriors posteriors;
  hmm::ForwardBackwardScratch fb_scratch;
  for (std::size_t c = 0; c < audio.size(); ++c) {
    z[c] = (audio[c].rowwise() - mean.transpose()).array().rowwise() * inv_scale.array();
    ones[c] = Eigen::MatrixXd::Ones(audio[c].rows(), 1);
    emissions.LogLikelihoods(face[c], log_b, scratch);
    WithContext(c < clip_names.size() ? clip_names[c] : fmt::format("clip {}", c), [&] {
      if (options.mode == RemapMode::kHard) {
        hmm::Viterbi(facial.initial, facial.transition, log_b, path, viterbi_scratch);
        weights[c] = Eigen::MatrixXd::Zero(log_b.rows(), n);
        for (Eigen::Index t = 0; t < log_b.rows(); ++t)
          weights[c](t, path.states[static_cast<std::size_t>(t)]) = 1.0;
      } else {
        hmm::ForwardBackward(facial.initial, facial.transition, log_b, posteriors, fb_scratch);
        weights[c] = posteriors.gamma;
      }
    });
  }

  hmm::GaussianFitOptions fit;
  fit.z = 0.0;  // algorithms.md §2 step 2: the plain weighted covariance
  fit.variance_floor = options.variance_floor;
  fit.min_weight = options.min_occupancy;
  const hmm::Gaussian global = hmm::FitGaussians(z, ones, fit).front();

  VocalRemapResult result;
  result.occupancy = Eigen::VectorXd::Zero(n);
  for (const Eigen::MatrixXd& w : weights) result.occupancy += w.colwise().sum().transpose();
  const std::vector<hmm::Gaussian> fitted =
      hmm::FitGaussians(z, weights, fit, std::vector<hmm::Gaussian>(static_cast<std::size_t>(n), global), ranks);
  result.vocal.initial = facial.initial;
  result.vocal.transition = facial.transition;
  result.vocal.outputs.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    if (result.occupancy(i) < options.min_occupancy) result.global_states.push_back(i);
    const hmm::Gaussian& g = fitted[static_cast<std::size_t>(i)];
    hmm::Gaussian& out = result.vocal.outputs[static_cast<std::size_t>(i)];
    out.mean = g.mean.cwiseProduct(scale) + mean;
    out.covariance = scale.asDiagonal() * g.covariance * scale.asDiagonal();
    out.covariance = (0.5 * (out.covariance + out.covariance.transpose())).eval();
  }
  WithContext("vocal remap: result", [&] { result.vocal.Validate(); });
  return result;
}

}  // namespace vox::synth
