#include "hmm/train_options.h"

#include <cmath>

#include "core/error.h"

namespace vox::hmm {

Estimator ParseEstimator(const std::string& name) {
  if (name == "entropic") return Estimator::kEntropic;
  if (name == "ml") return Estimator::kMaximumLikelihood;
  Fail("unknown estimator '{}' (expected 'entropic' or 'ml')", name);
}

const char* EstimatorName(Estimator e) {
  return e == Estimator::kEntropic ? "entropic" : "ml";
}

Initialisation ParseInitialisation(const std::string& name) {
  if (name == "kmeans") return Initialisation::kKMeans;
  if (name == "random") return Initialisation::kRandom;
  Fail("unknown initialisation '{}' (expected 'kmeans' or 'random')", name);
}

const char* InitialisationName(Initialisation i) {
  return i == Initialisation::kKMeans ? "kmeans" : "random";
}

void TrainOptions::Validate() const {
  if (states < 1) FailOption("training: states must be >= 1 (got {})", states);
  if (max_iterations < 0) FailOption("training: max_iterations must be >= 0 (got {})", max_iterations);
  if (!(tolerance >= 0) || !std::isfinite(tolerance))
    FailOption("training: tolerance must be finite and >= 0 (got {})", tolerance);
  if (trim_interval < 1) FailOption("training: trim_interval must be >= 1 (got {})", trim_interval);
  if (!(variance_floor > 0) || !std::isfinite(variance_floor))
    FailOption("training: variance_floor must be positive and finite (got {})", variance_floor);
  if (initialisation != Initialisation::kKMeans && initialisation != Initialisation::kRandom)
    FailOption("training: initialisation must be kKMeans or kRandom (got {})",
         static_cast<int>(initialisation));
  if (kmeans_iterations < 0)
    FailOption("training: kmeans_iterations must be >= 0 (got {})", kmeans_iterations);
  if (!(init_jitter >= 0) || !std::isfinite(init_jitter))
    FailOption("training: init_jitter must be finite and >= 0 (got {})", init_jitter);
  if (estimator == Estimator::kEntropic) z.Validate();
}

double TrainOptions::ZAt(int iteration) const {
  return estimator == Estimator::kMaximumLikelihood ? 0.0 : z.At(iteration);
}

}  // namespace vox::hmm
