#include "preview/figure8_plot.h"

#include <fmt/format.h>

#include "hmm/gaussian_hmm.h"
#include "hmm/viterbi.h"
#include "render/plot2d.h"
#include "synth/pos_vel_states.h"
#include "synth/trajectory_solver.h"

namespace vox::preview {
namespace {

// Transitions weaker than this are not drawn: an ML model has every transition alive at tiny
// probabilities, and drawing them all would hide the structure Figure 4 shows.
constexpr double kMinDrawnTransition = 0.01;

void DrawModel(render::Panel& panel, const eval::Figure8Data& data, const hmm::GaussianHmm& model,
               const std::string& title) {
  panel.Scatter(data.noisy, render::colors::kGray, 1.2);
  const int n = model.States();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d mi = model.outputs[i].mean.head<2>();
    for (int j = 0; j < n; ++j) {
      if (i == j || model.transition(i, j) < kMinDrawnTransition) continue;
      panel.Arc(mi, model.outputs[j].mean.head<2>(), 0.2, render::colors::kGreen);
    }
  }
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d mi = model.outputs[i].mean.head<2>();
    const Eigen::Matrix2d cov = model.outputs[i].covariance.topLeftCorner<2, 2>();
    panel.CovarianceEllipse(mi, cov, 2.0, render::colors::kBlue);
    panel.Cross(mi, render::colors::kRed, 4, 2);
  }
  panel.Title(title);
  panel.Border();
}

void DrawTrajectory(render::Panel& panel, const eval::Figure8Data& test, const Eigen::MatrixXd& y,
                    const std::string& title) {
  panel.Polyline(test.clean, render::colors::kGray, 1);
  panel.Polyline(y, render::colors::kRed, 1);
  panel.Scatter(y, render::colors::kRed, 1.8);
  panel.Title(title);
  panel.Border();
}

}  // namespace

void DrawFigure8(const eval::Figure8Result& r, const std::filesystem::path& png) {
  render::DataBounds bounds;
  bounds.Include(r.train.noisy);
  bounds.Include(r.test.clean);
  bounds = bounds.Padded(0.08);

  render::Figure figure(2, 3, 420, 300);
  const auto& ent = r.entropic.training.model;
  const auto& ml = r.conventional.training.model;
  auto p = figure.MakePanel(0, 0, bounds);
  DrawModel(p, r.train, ent,
            fmt::format("entropic HMM: {} states, H {:.3f} bits/frame", ent.States(),
                        r.entropic.diagnostics.entropy_rate_bits));
  p = figure.MakePanel(0, 1, bounds);
  DrawModel(p, r.train, ml,
            fmt::format("conventional HMM: {} states, H {:.3f} bits/frame", ml.States(),
                        r.conventional.diagnostics.entropy_rate_bits));
  p = figure.MakePanel(0, 2, bounds);
  DrawTrajectory(p, r.test, r.pos_vel, fmt::format("eq. 3 pos+vel: RMS {:.4f}", r.pos_vel_rms));
  p = figure.MakePanel(1, 0, bounds);
  DrawTrajectory(p, r.test, r.pos_only, fmt::format("positions only: RMS {:.4f}", r.pos_only_rms));
  p = figure.MakePanel(1, 1, bounds);
  DrawTrajectory(p, r.test, r.pos_smooth,
                 fmt::format("positions + smoothing: RMS {:.4f}", r.pos_smooth_rms));

  // The conventional model's own eq. 3 synthesis on the same test laps, for comparison.
  const Eigen::MatrixXd log_b = hmm::EmissionModel(ml).LogLikelihoods(r.test.observations);
  const auto path = hmm::Viterbi(ml.initial, ml.transition, log_b).states;
  const Eigen::MatrixXd y_ml = synth::TrajectorySynthesizer(synth::PosVelStates(ml)).Run(path);
  p = figure.MakePanel(1, 2, bounds);
  DrawTrajectory(p, r.test, y_ml,
                 fmt::format("conventional, eq. 3: RMS {:.4f}", eval::RmsError(y_ml, r.test.clean)));
  figure.SavePng(png);
}

}  // namespace vox::preview
