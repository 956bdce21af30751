// Mesh of SSD trackers with springs, relaxed jointly per frame; multi-pass spring estimation.
// TR-98-20 §2.1, algorithms.md §7.2 (coupled linear system, dense Cholesky for ~25 points).
#include "track/mesh/mesh_tracker.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "core/error.h"
#include "core/log.h"
#include "track/mesh/mesh_images.h"
#include "track/mesh/ssd_patch.h"

namespace vox::track {

void TrackOptions::Validate() const {
  if (patch_radius < 3 || patch_radius > 20) FailOption("track: patch radius {} not in [3, 20]", patch_radius);
  if (lip_patch_radius < 3 || lip_patch_radius > 20)
    FailOption("track: lip patch radius {} not in [3, 20]", lip_patch_radius);
  if (pyramid_levels < 1 || pyramid_levels > 6) FailOption("track: pyramid levels {} not in [1, 6]", pyramid_levels);
  if (iterations < 1) FailOption("track: iterations must be at least 1");
  if (passes < 1 || passes > 20) FailOption("track: --passes {} not in [1, 20]", passes);
  if (!(intensity_sigma > 0) || !(spring_weight >= 0) || !(initial_spring_sd > 0) ||
      !(min_spring_sd > 0) || !(residual_clip > 0) || !(texture_half > 0) || !(step_tolerance > 0) ||
      !(lip_residual_clip > 0) || !(lip_intensity_sigma > 0) || !(lip_texture_half > 0))
    FailOption("track: scales and tolerances must be positive");
  if (!(ncc_zero < ncc_full)) FailOption("track: ncc_zero must be below ncc_full");
  if (!(lip_ncc_zero < lip_ncc_full)) FailOption("track: lip_ncc_zero must be below lip_ncc_full");
}

namespace {

struct Springs {
  std::vector<cv::Point2d> rest;  // p_k - p_l in the head-fixed frame
  std::vector<double> kappa;      // stiffness, 1/px²
};

// Confidence-weighted sums of each edge's head-fixed offset over a pass.
struct EdgeStats {
  std::vector<double> w, mx, my, sq;
  explicit EdgeStats(size_t n) : w(n), mx(n), my(n), sq(n) {}
};

class Pass {
 public:
  Pass(const FaceTemplate& face, const TrackOptions& o, const Springs& springs,
       const std::vector<cv::Point2d>& initial, const PointPrior* prior)
      : face_(face), o_(o), springs_(springs), initial_(initial), prior_(prior), stable_(face.StableIndices()),
        images_(face, o) {
    const int k = face.size();
    const int dim = 2 * k;
    spring_matrix_.setZero(dim, dim);
    if (o.use_springs)
      for (size_t e = 0; e < face.edges.size(); ++e) {
        const auto [a, b] = face.edges[e];
        const double kap = springs.kappa[e];
        for (int c = 0; c < 2; ++c) {
          spring_matrix_(2 * a + c, 2 * a + c) += kap;
          spring_matrix_(2 * b + c, 2 * b + c) += kap;
          spring_matrix_(2 * a + c, 2 * b + c) -= kap;
          spring_matrix_(2 * b + c, 2 * a + c) -= kap;
        }
      }
    // A whisper of damping keeps the system definite when every tracker is lost.
    spring_matrix_.diagonal().array() += 1e-3;
    a_.resize(dim, dim);
    rhs_.resize(dim);
    const int r = images_.max_radius();
    scratch_.resize((2 * r + 1) * (2 * r + 1));
    weight_.assign(k, 0.0);
  }

  void Run(FrameSource& source, int start, Tracks* out, EdgeStats* stats) {
    source.Rewind();
    cv::Mat gray, bgr;
    double time = 0;
    std::vector<double> times;
    std::vector<std::vector<cv::Point2d>> pos;
    std::vector<std::vector<double>> confs;
    std::vector<Similarity> heads;
    for (int t = 0; source.Next(&gray, images_.wants_colour() ? &bgr : nullptr, &time); ++t) {
      if (t < start) {
        p_ = initial_;
        conf_.assign(face_.size(), 0.0);
      } else {
        // The lip channel's region follows the lip points from the frame before.
        if (t == start) images_.Start(source.name(), bgr, initial_);
        images_.Build(source.name(), t, gray, bgr, t == start ? initial_ : p_);
        if (t == start) {
          InitTemplates();
        } else {
          if (prior_ && t >= prior_->x.rows()) Fail("{}: the landmark prior has no frame {}", source.name(), t);
          TrackFrame(t);
        }
        Confidence();
      }
      times.push_back(time);
      pos.push_back(p_);
      confs.push_back(conf_);
      heads.push_back(head_);
      Accumulate(stats);
    }
    if (times.empty()) Fail("{}: video has no frames", source.name());
    if (static_cast<int>(times.size()) <= start) Fail("{}: no frame {} to start from", source.name(), start);
    const int k = face_.size();
    out->Resize(static_cast<int>(times.size()), k);
    out->time_s = times;
    out->head = heads;
    for (size_t t = 0; t < times.size(); ++t)
      for (int i = 0; i < k; ++i) {
        out->x(t, i) = pos[t][i].x;
        out->y(t, i) = pos[t][i].y;
        const cv::Point2d r = heads[t].ApplyInverse(pos[t][i]);
        out->rx(t, i) = r.x;
        out->ry(t, i) = r.y;
        out->conf(t, i) = confs[t][i];
      }
  }

 private:
  void InitTemplates() {
    const int k = face_.size();
    models_.assign(k, std::vector<PatchModel>(o_.pyramid_levels));
    texture_.assign(k, 0.0);
    for (int i = 0; i < k; ++i) {
      const PatchScales& sc = images_.scales(i);
      for (int l = 0; l < o_.pyramid_levels; ++l)
        models_[i][l] = MakePatchModel(images_.Image(i, l), images_.At(i, initial_[i], l), sc.radius);
      const double lam = models_[i][0].MinEigenPerPixel();
      texture_[i] = lam / (lam + sc.texture_half);
    }
    p_ = initial_;
    head_ = Similarity{};
  }

  void TrackFrame(int t) {
    const int k = face_.size();
    for (int l = o_.pyramid_levels - 1; l >= 0; --l) {
      const double s = double(1 << l);
      for (int it = 0; it < o_.iterations; ++it) {
        a_ = spring_matrix_;
        rhs_.setZero();
        const cv::Matx22d warp = Warp();
        const cv::Matx22d inv_t = warp.inv().t();
        for (int i = 0; i < k; ++i) {
          const PatchModel& m = models_[i][l];
          const PatchScales& sc = images_.scales(i);
          const PatchFit fit = Linearise(images_.Image(i, l), images_.At(i, p_[i], l), m, sc.clip, warp, scratch_.data());
          const double w = (fit.inside < 1.0 ? 0.0 : sc.NccWeight(fit.ncc)) * sc.info;
          weight_[i] = w;
          // Jacobian with respect to full-resolution image coordinates is A⁻ᵀ ∇T / s.
          const cv::Matx22d h = inv_t * cv::Matx22d(m.h11, m.h12, m.h12, m.h22) * inv_t.t();
          const cv::Vec2d b = inv_t * cv::Vec2d(fit.bx, fit.by);
          a_(2 * i, 2 * i) += w * h(0, 0) / (s * s);
          a_(2 * i, 2 * i + 1) += w * h(0, 1) / (s * s);
          a_(2 * i + 1, 2 * i) += w * h(1, 0) / (s * s);
          a_(2 * i + 1, 2 * i + 1) += w * h(1, 1) / (s * s);
          rhs_(2 * i) += w * b[0] / s;
          rhs_(2 * i + 1) += w * b[1] / s;
        }
        if (o_.use_springs)
          for (size_t e = 0; e < face_.edges.size(); ++e) {
            const auto [a, b] = face_.edges[e];
            const cv::Point2d f = springs_.kappa[e] * (p_[a] - p_[b] - head_.ApplyLinear(springs_.rest[e]));
            rhs_(2 * a) -= f.x;
            rhs_(2 * a + 1) -= f.y;
            rhs_(2 * b) += f.x;
            rhs_(2 * b + 1) += f.y;
          }
        if (prior_)
          for (int i = 0; i < k; ++i) {
            const double lam = prior_->weight(t, i);
            if (!(lam > 0)) continue;
            a_(2 * i, 2 * i) += lam;
            a_(2 * i + 1, 2 * i + 1) += lam;
            rhs_(2 * i) += lam * (prior_->x(t, i) - p_[i].x);
            rhs_(2 * i + 1) += lam * (prior_->y(t, i) - p_[i].y);
          }
        llt_.compute(a_);
        const Eigen::VectorXd delta = llt_.solve(rhs_);
        double biggest = 0;
        for (int i = 0; i < k; ++i) {
          p_[i] += cv::Point2d(delta(2 * i), delta(2 * i + 1));
          biggest = std::max({biggest, std::abs(delta(2 * i)), std::abs(delta(2 * i + 1))});
        }
        if (biggest / s < o_.step_tolerance) break;
      }
      UpdateHead();
    }
  }

  // The head's rotation and scale since the template frame: patches are sampled through it so
  // the templates turn and grow with the face (XVision's rotation-and-scale SSD, here driven by
  // the mesh's head estimate instead of per-patch parameters, which 17 px patches pin poorly).
  cv::Matx22d Warp() const {
    if (!o_.warp_templates) return cv::Matx22d::eye();
    const cv::Point2d ex = head_.ApplyLinear({1, 0}), ey = head_.ApplyLinear({0, 1});
    return {ex.x, ey.x, ex.y, ey.y};
  }

  // Head similarity from the stable points, weighted by how well their trackers fit.
  void UpdateHead() {
    std::vector<cv::Point2d> from, to;
    std::vector<double> w;
    for (int i : stable_) {
      from.push_back(initial_[i]);
      to.push_back(p_[i]);
      w.push_back(weight_[i]);
    }
    head_ = FitSimilarity(from, to, w, head_);
  }

  void Confidence() {
    const int k = face_.size();
    conf_.assign(k, 0.0);
    const cv::Matx22d warp = Warp();
    for (int i = 0; i < k; ++i) {
      const PatchScales& sc = images_.scales(i);
      const PatchFit fit =
          Linearise(images_.Image(i, 0), images_.At(i, p_[i], 0), models_[i][0], sc.clip, warp, scratch_.data());
      conf_[i] = sc.NccWeight(fit.ncc) * texture_[i] * fit.inside * fit.inside;
      weight_[i] = fit.inside < 1.0 ? 0.0 : sc.NccWeight(fit.ncc);
    }
  }

  void Accumulate(EdgeStats* st) const {
    for (size_t e = 0; e < face_.edges.size(); ++e) {
      const auto [a, b] = face_.edges[e];
      const double w = std::min(conf_[a], conf_[b]);
      if (!(w > 0)) continue;
      const cv::Point2d d = head_.ApplyInverse(p_[a]) - head_.ApplyInverse(p_[b]);
      st->w[e] += w;
      st->mx[e] += w * d.x;
      st->my[e] += w * d.y;
      st->sq[e] += w * (d.x * d.x + d.y * d.y);
    }
  }

  const FaceTemplate& face_;
  const TrackOptions& o_;
  const Springs& springs_;
  const std::vector<cv::Point2d>& initial_;
  const PointPrior* prior_;
  const std::vector<int> stable_;
  MeshImages images_;
  std::vector<std::vector<PatchModel>> models_;
  std::vector<double> texture_, conf_, weight_;
  std::vector<cv::Point2d> p_;
  Similarity head_;
  Eigen::MatrixXd spring_matrix_, a_;
  Eigen::VectorXd rhs_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  std::vector<float> scratch_;
};

}  // namespace

MeshTracker::MeshTracker(FaceTemplate face, TrackOptions options)
    : face_(std::move(face)), options_(options) {
  options_.Validate();
}

Tracks MeshTracker::Track(FrameSource& source, const std::vector<cv::Point2d>& initial, int start,
                          const PointPrior* prior) const {
  VOX_ASSERT(static_cast<int>(initial.size()) == face_.size());
  if (prior)
    VOX_ASSERT(prior->x.cols() == face_.size() && prior->y.cols() == face_.size() &&
               prior->weight.cols() == face_.size() && prior->y.rows() == prior->x.rows() &&
               prior->weight.rows() == prior->x.rows());
  Springs springs;
  for (const auto& [a, b] : face_.edges) {
    springs.rest.push_back(initial[a] - initial[b]);
    springs.kappa.push_back(options_.spring_weight /
                            (options_.initial_spring_sd * options_.initial_spring_sd));
  }
  Tracks out;
  const double min_var = options_.min_spring_sd * options_.min_spring_sd;
  for (int pass = 0; pass < options_.passes; ++pass) {
    EdgeStats stats(face_.edges.size());
    Pass(face_, options_, springs, initial, prior).Run(source, start, &out, &stats);
    LogDebug("track: {} pass {}: mean confidence {:.3f}", source.name(), pass + 1, out.conf.mean());
    // TR-98-20 §2.1: "record the mean and variance of the distance between pairs of trackers,
    // and use this to revise the spring properties".
    for (size_t e = 0; e < face_.edges.size(); ++e) {
      if (!(stats.w[e] > 1.0)) continue;  // under one confidently tracked frame: keep the prior
      const cv::Point2d mean(stats.mx[e] / stats.w[e], stats.my[e] / stats.w[e]);
      const double var = (stats.sq[e] / stats.w[e] - mean.dot(mean)) / 2;
      springs.rest[e] = mean;
      springs.kappa[e] = options_.spring_weight / std::max(var, min_var);
    }
  }
  out.names.clear();
  for (const TemplatePoint& p : face_.points) out.names.push_back(p.name);
  out.edges = face_.edges;
  out.fps = source.fps();
  return out;
}

}  // namespace vox::track
