#include "eval/metrics.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/numeric.h"

namespace vox::eval {
namespace {

// Relative floor on eq. 4's denominator: y = -x would divide by zero; 1e-12 caps Err at 2e12.
constexpr double kErrFloor = 1e-12;

int IndexOf(const std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) Fail("metrics: point '{}' is not in the template", name);
  return static_cast<int>(it - names.begin());
}

double Distance(const Eigen::MatrixXd& m, Eigen::Index t, int a, int b) {
  return std::hypot(m(t, 2 * a) - m(t, 2 * b), m(t, 2 * a + 1) - m(t, 2 * b + 1));
}

// Sums that pool across sequences; Finish() turns them into metrics.
struct Sums {
  double err_num = 0, err_den = 0;
  double sq_px = 0, sq_iod = 0, vel_sq_px = 0, iod_frames = 0;
  long points = 0, vel_points = 0, frames = 0;
  std::vector<double> open_pred, open_true;
};

void Accumulate(const Eigen::MatrixXd& pred, const Eigen::MatrixXd& truth,
                const std::vector<std::string>& names, const MetricsOptions& o,
                const Eigen::RowVectorXd& reference, bool open_in_iod, Sums& s) {
  const auto p = static_cast<Eigen::Index>(names.size());
  if (truth.cols() != 2 * p || pred.cols() != 2 * p || pred.rows() != truth.rows())
    Fail("metrics: prediction is {} x {}, truth {} x {}, {} points need {} columns", pred.rows(),
         pred.cols(), truth.rows(), truth.cols(), p, 2 * p);
  if (truth.rows() == 0) Fail("metrics: empty sequence");
  if (reference.size() != 0 && reference.size() != 2 * p)
    Fail("metrics: reference face has {} coordinates, {} points need {}", reference.size(), p, 2 * p);
  RequireFinite(pred, "metrics: prediction");
  RequireFinite(truth, "metrics: ground truth");
  const int le = IndexOf(names, o.left_eye), re = IndexOf(names, o.right_eye);
  const int ul = IndexOf(names, o.upper_lip), ll = IndexOf(names, o.lower_lip);
  const Eigen::Index t_count = truth.rows();

  double iod = 0;
  for (Eigen::Index t = 0; t < t_count; ++t) iod += Distance(truth, t, le, re);
  iod /= static_cast<double>(t_count);
  if (!(iod > 0)) Fail("metrics: ground-truth eye corners coincide (inter-ocular distance 0)");

  // algorithms.md §6: centre both by the same face.
  const Eigen::RowVectorXd centre = reference.size() ? reference : Eigen::RowVectorXd(truth.colwise().mean());
  const Eigen::MatrixXd x = pred.rowwise() - centre, y = truth.rowwise() - centre;
  s.err_num += (x - y).squaredNorm();
  s.err_den += (x + y).squaredNorm();

  const Eigen::MatrixXd diff = pred - truth;
  const double sq = diff.squaredNorm();  // sum over frames and points of dx^2 + dy^2
  s.sq_px += sq;
  s.sq_iod += sq / (iod * iod);
  s.points += static_cast<long>(t_count * p);
  if (t_count > 1) {
    const Eigen::MatrixXd dv = diff.bottomRows(t_count - 1) - diff.topRows(t_count - 1);
    s.vel_sq_px += dv.squaredNorm();
    s.vel_points += static_cast<long>((t_count - 1) * p);
  }
  for (Eigen::Index t = 0; t < t_count; ++t) {
    const double scale = open_in_iod ? 1.0 / iod : 1.0;
    s.open_pred.push_back(Distance(pred, t, ul, ll) * scale);
    s.open_true.push_back(Distance(truth, t, ul, ll) * scale);
  }
  s.iod_frames += iod * static_cast<double>(t_count);
  s.frames += static_cast<long>(t_count);
}

TrajectoryMetrics Finish(const Sums& s, double constant_sd) {
  TrajectoryMetrics m;
  m.err_numerator = s.err_num;
  m.err_denominator = s.err_den;
  m.err = ErrRatio(s.err_num, s.err_den);
  m.rmse_px = std::sqrt(s.sq_px / static_cast<double>(s.points));
  m.rmse_iod = std::sqrt(s.sq_iod / static_cast<double>(s.points));
  m.vel_rmse_px = s.vel_points ? std::sqrt(s.vel_sq_px / static_cast<double>(s.vel_points)) : 0.0;
  const auto n = static_cast<Eigen::Index>(s.open_pred.size());
  m.mouth_r = PearsonR(Eigen::Map<const Eigen::VectorXd>(s.open_pred.data(), n),
                       Eigen::Map<const Eigen::VectorXd>(s.open_true.data(), n), constant_sd,
                       &m.mouth_r_defined);
  // How much the mouth moves against how much it really moved: the s.d. of the predicted opening
  // over the true one's (0 when the truth never moves).
  auto sd = [](const std::vector<double>& v) {
    const Eigen::Map<const Eigen::VectorXd> e(v.data(), static_cast<Eigen::Index>(v.size()));
    return v.size() > 1 ? std::sqrt((e.array() - e.mean()).square().sum() / static_cast<double>(v.size())) : 0.0;
  };
  const double sd_true = sd(s.open_true);
  m.mouth_sd_ratio = sd_true > constant_sd ? sd(s.open_pred) / sd_true : 0.0;
  m.iod_px = s.iod_frames / static_cast<double>(s.frames);
  m.frames = s.frames;
  return m;
}

}  // namespace

void MetricsOptions::Validate() const {
  if (!(constant_opening_px >= 0))
    FailOption("metrics: constant opening tolerance {} must be >= 0", constant_opening_px);
  if (left_eye == right_eye) FailOption("metrics: left and right eye are both '{}'", left_eye);
  if (upper_lip == lower_lip) FailOption("metrics: upper and lower lip are both '{}'", upper_lip);
}

double ErrRatio(double numerator, double denominator) {
  const double magnitude = 0.5 * (numerator + denominator);  // ||x||^2 + ||y||^2
  if (magnitude <= 0) return 0.0;                             // x = y = 0: a perfect match
  return numerator / std::max(denominator, kErrFloor * magnitude);
}

double PearsonR(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double constant_sd,
                bool* defined) {
  VOX_ASSERT(a.size() == b.size());
  *defined = false;
  if (a.size() < 2) return 0.0;
  const Eigen::VectorXd da = a.array() - a.mean(), db = b.array() - b.mean();
  const double n = static_cast<double>(a.size());
  const double sa = std::sqrt(da.squaredNorm() / n), sb = std::sqrt(db.squaredNorm() / n);
  if (!(sa > constant_sd) || !(sb > constant_sd)) return 0.0;
  *defined = true;
  return std::clamp(da.dot(db) / (n * sa * sb), -1.0, 1.0);
}

TrajectoryMetrics EvaluateTrajectory(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& truth,
                                     const std::vector<std::string>& point_names,
                                     const MetricsOptions& options,
                                     const Eigen::RowVectorXd& reference_face) {
  options.Validate();
  Sums s;
  Accumulate(predicted, truth, point_names, options, reference_face, false, s);
  return Finish(s, options.constant_opening_px);
}

TrajectoryMetrics EvaluatePooled(const std::vector<Eigen::MatrixXd>& predicted,
                                 const std::vector<Eigen::MatrixXd>& truth,
                                 const std::vector<std::string>& point_names,
                                 const MetricsOptions& options,
                                 const Eigen::RowVectorXd& reference_face) {
  options.Validate();
  if (predicted.size() != truth.size())
    Fail("metrics: {} predicted sequences for {} ground-truth sequences", predicted.size(),
         truth.size());
  if (truth.empty()) Fail("metrics: no sequences");
  Sums s;
  for (std::size_t i = 0; i < truth.size(); ++i)
    WithContext(fmt::format("sequence {}", i), [&] {
      Accumulate(predicted[i], truth[i], point_names, options, reference_face, true, s);
    });
  // Openings are in IODs here, so the constant threshold is converted by the mean IOD.
  return Finish(s, options.constant_opening_px * static_cast<double>(s.frames) / s.iod_frames);
}

}  // namespace vox::eval
