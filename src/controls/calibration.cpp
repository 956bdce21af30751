#include "controls/calibration.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.h"
#include "model/voxface_model.h"

namespace vox::controls {

const std::vector<double>& CalibrationPercentiles() {
  static const std::vector<double> p = {1, 2, 5, 10, 25, 50, 75, 90, 95, 98, 99};
  return p;
}

double Calibration::At(Measure m, double p) const {
  const std::vector<double>& ps = CalibrationPercentiles();
  const auto it = std::find(ps.begin(), ps.end(), p);
  VOX_ASSERT(it != ps.end());
  return percentiles(static_cast<int>(m), it - ps.begin());
}

nlohmann::json Calibration::ToJson() const {
  nlohmann::json values = nlohmann::json::object();
  for (int m = 0; m < kMeasureCount; ++m) {
    std::vector<double> row(percentiles.cols());
    for (Eigen::Index k = 0; k < percentiles.cols(); ++k) row[k] = percentiles(m, k);
    values[MeasureNames()[m]] = row;
  }
  return {{"source", source}, {"percentiles", CalibrationPercentiles()}, {"measures", values}};
}

Calibration Calibration::FromJson(const nlohmann::json& j) {
  return WithContext("controls calibration", [&] {
    if (!j.is_object() || !j.contains("measures") || !j["measures"].is_object()) Fail("no measures");
    if (!j.contains("percentiles") || j["percentiles"] != nlohmann::json(CalibrationPercentiles()))
      Fail("percentiles are not {}", nlohmann::json(CalibrationPercentiles()).dump());
    Calibration c;
    // value() would throw nlohmann's type_error for a non-string, not a line naming the field.
    if (j.contains("source") && !j["source"].is_string()) Fail("'source' is not a string");
    c.source = j.value("source", "");
    const auto n = static_cast<Eigen::Index>(CalibrationPercentiles().size());
    c.percentiles.resize(kMeasureCount, n);
    for (int m = 0; m < kMeasureCount; ++m) {
      const std::string& name = MeasureNames()[m];
      const nlohmann::json& row = j["measures"].value(name, nlohmann::json());
      if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != n) Fail("measure '{}' has no {} values", name, n);
      for (Eigen::Index k = 0; k < n; ++k) {
        if (!row[k].is_number() || !std::isfinite(row[k].get<double>())) Fail("measure '{}' holds a non-number", name);
        c.percentiles(m, k) = row[k].get<double>();
        if (k > 0 && c.percentiles(m, k) < c.percentiles(m, k - 1)) Fail("measure '{}' is not ascending", name);
      }
    }
    return c;
  });
}

Calibration Calibrate(const Eigen::MatrixXd& measures, const Eigen::VectorXd& weights) {
  const Eigen::Index frames = measures.rows();
  if (frames == 0) Fail("controls calibration: no frames");
  if (weights.size() != 0 && weights.size() != frames) Fail("controls calibration: {} weights for {} frames", weights.size(), frames);
  const std::vector<double>& ps = CalibrationPercentiles();
  Calibration c;
  c.source = "training_frames";
  c.percentiles.resize(measures.cols(), static_cast<Eigen::Index>(ps.size()));
  std::vector<Eigen::Index> order(static_cast<std::size_t>(frames));
  for (Eigen::Index m = 0; m < measures.cols(); ++m) {
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return measures(a, m) < measures(b, m); });
    // Weighted order statistics: sample i sits at the middle of its weight's span of the total,
    // and a percentile interpolates between the two samples around it (Hazen's positions, the
    // unweighted case's (i + 0.5) / n).
    std::vector<double> at(order.size());
    double total = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
      const double w = weights.size() ? weights(order[i]) : 1.0;
      at[i] = total + w / 2;
      total += w;
    }
    if (!(total > 0)) Fail("controls calibration: the weights sum to {}", total);
    for (std::size_t k = 0; k < ps.size(); ++k) {
      const double target = ps[k] / 100 * total;
      const auto hi = std::lower_bound(at.begin(), at.end(), target) - at.begin();
      double v;
      if (hi == 0) {
        v = measures(order.front(), m);
      } else if (hi == static_cast<std::ptrdiff_t>(at.size())) {
        v = measures(order.back(), m);
      } else {
        const double a = at[hi - 1], b = at[hi];
        const double f = b > a ? (target - a) / (b - a) : 0;
        v = (1 - f) * measures(order[hi - 1], m) + f * measures(order[hi], m);
      }
      c.percentiles(m, static_cast<Eigen::Index>(k)) = v;
    }
  }
  return c;
}

Calibration ModelCalibration(const model::VoxfaceModel& model) {
  const face::FaceSpace& space = model.face_space;
  if (model.provenance.is_object() && model.provenance.contains("controls_calibration"))
    return Calibration::FromJson(model.provenance["controls_calibration"]);
  // Older models: each facial state's mean face (its observation's position half), weighted by
  // the frames its Viterbi path held in training (the remap's occupancy) when recorded.
  const hmm::GaussianHmm& facial = model.facial;
  const int k = space.components();
  Eigen::MatrixXd positions(facial.States(), k);
  for (int s = 0; s < facial.States(); ++s) positions.row(s) = facial.outputs[static_cast<std::size_t>(s)].mean.head(k).transpose();
  Eigen::VectorXd weights = Eigen::VectorXd::Ones(facial.States());
  const nlohmann::json& p = model.provenance;
  if (p.is_object() && p.contains("vocal_remap") && p["vocal_remap"].contains("occupancy")) {
    const nlohmann::json& occ = p["vocal_remap"]["occupancy"];
    if (occ.is_array() && static_cast<int>(occ.size()) == facial.States())
      for (int s = 0; s < facial.States(); ++s) {
        // The model file's own data: a string here once escaped as nlohmann's type_error.
        if (!occ[s].is_number())
          Fail("model provenance: vocal_remap occupancy of state {} is not a number", s);
        weights(s) = std::max(0.0, occ[s].get<double>());
      }
  }
  if (!(weights.sum() > 0)) weights.setOnes();
  const FaceMeasurer measurer(space.point_names(), space.mean_face());
  Calibration c = Calibrate(measurer.Compute(space.ToPoints(positions)), weights);
  c.source = "hmm_states";
  return c;
}

}  // namespace vox::controls
