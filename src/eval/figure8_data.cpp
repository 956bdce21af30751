#include "eval/figure8_data.h"

#include <cmath>
#include <random>

#include "core/error.h"
#include "core/numeric.h"

namespace vox::eval {

void Figure8Options::Validate() const {
  if (frames < 1) FailOption("figure8: frames must be >= 1, got {}", frames);
  if (!std::isfinite(period_frames) || period_frames <= 0)
    FailOption("figure8: period_frames must be > 0, got {}", period_frames);
  if (!std::isfinite(noise_sigma) || noise_sigma < 0)
    FailOption("figure8: noise_sigma must be >= 0, got {}", noise_sigma);
  if (!std::isfinite(phase)) FailOption("figure8: phase must be finite");
}

Eigen::Vector2d Figure8Point(double theta) {
  // Lissajous 1:2 — x completes one period while y completes two, tracing an eight.
  return {std::sin(theta), 0.5 * std::sin(2.0 * theta)};
}

Figure8Data MakeFigure8(const Figure8Options& options) {
  options.Validate();
  const int frames = options.frames;
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const auto theta = [&](int t) { return options.phase + 2.0 * M_PI * t / options.period_frames; };
  // Noise is drawn in frame order starting with the pre-roll sample, so a given seed always
  // yields the same data.
  const Eigen::Vector2d pre_clean = Figure8Point(theta(-1));
  Eigen::Vector2d previous;
  previous << pre_clean.x() + options.noise_sigma * noise(rng),
      pre_clean.y() + options.noise_sigma * noise(rng);
  Figure8Data data;
  data.clean.resize(frames, 2);
  data.noisy.resize(frames, 2);
  data.observations.resize(frames, 4);
  for (int t = 0; t < frames; ++t) {
    const Eigen::Vector2d c = Figure8Point(theta(t));
    Eigen::Vector2d y;
    y << c.x() + options.noise_sigma * noise(rng), c.y() + options.noise_sigma * noise(rng);
    data.clean.row(t) = c.transpose();
    data.noisy.row(t) = y.transpose();
    data.observations.row(t) << y.transpose(), (y - previous).transpose();
    previous = y;
  }
  RequireFinite(data.observations, "figure8: observations");
  return data;
}

double RmsError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    Fail("rms error: trajectories differ in size ({}x{} vs {}x{})", a.rows(), a.cols(), b.rows(),
         b.cols());
  if (a.rows() == 0) Fail("rms error: empty trajectories");
  return std::sqrt((a - b).rowwise().squaredNorm().mean());
}

}  // namespace vox::eval
