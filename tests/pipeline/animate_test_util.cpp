#include "features/feature_config_json.h"
#include "pipeline/animate_test_util.h"

#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "features/feature_pipeline.h"
#include "hmm/baum_welch.h"
#include "pipeline/clip_data.h"
#include "synth/vocal_hmm.h"
#include "video/png.h"

namespace vox::pipeline::testing {
namespace {

class VectorSource : public audio::AudioSource {
 public:
  VectorSource(std::vector<float> s, std::string name) : s_(std::move(s)), name_(std::move(name)) {}
  int sample_rate() const override { return kRate; }
  int source_rate() const override { return kRate; }
  int source_channels() const override { return 1; }
  const std::string& name() const override { return name_; }
  std::size_t Read(float* out, std::size_t max) override {
    const std::size_t n = std::min(max, s_.size() - pos_);
    std::copy_n(s_.begin() + static_cast<std::ptrdiff_t>(pos_), n, out);
    pos_ += n;
    return n;
  }

 private:
  std::vector<float> s_;
  std::string name_;
  std::size_t pos_ = 0;
};

// Is time `t` inside a tone segment?
bool InTone(const std::vector<double>& segments, double t) {
  double start = 0;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    if (t < start + segments[k]) return k % 2 == 1;
    start += segments[k];
  }
  return false;
}

model::VoxfaceModel Train(bool normalize) {
  const std::vector<double> segments(16, 0.8);
  const std::vector<float> samples = Recording(segments, 140);
  // Features with a small configuration (RASTA-PLP + energy, no deltas) at 25 fps.
  features::FeaturePipelineOptions features = DefaultVocalFeatures();
  features.features.groups = {features::FeatureGroup::kRastaPlp, features::FeatureGroup::kEnergy};
  features.deltas = false;
  features.fps = {25, 1};
  features.normalize = normalize;
  features::FeatureTable table;
  auto source = MemorySource(samples);
  features::ExtractFeatures(*source, features, &table);
  // The face: lip_top fixed, lip_bottom and jaw drop while the tone sounds, tracker noise.
  const Eigen::Index frames = table.values.rows();
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0, 0.3);
  Eigen::MatrixXd points(frames, 6);
  for (Eigen::Index t = 0; t < frames; ++t) {
    const double gap = InTone(segments, static_cast<double>(t) / 25.0) ? kOpen : kClosed;
    points.row(t) << 60 + noise(rng), 50 + noise(rng), 60 + noise(rng), 50 + gap + noise(rng),
        60 + noise(rng), 75 + 0.5 * gap + noise(rng);
  }
  model::VoxfaceModel m;
  m.frame_rate.num = 25;
  m.frame_rate.den = 1;
  m.mesh_edges = {{0, 1}, {1, 2}};
  m.face_space = face::FaceSpace::Fit({points}, {"lip_top", "lip_bottom", "jaw"}, face::PcaOptions{});
  const std::vector<Eigen::MatrixXd> obs = m.face_space.Observations({points});
  hmm::TrainOptions train;
  train.states = 3;
  train.estimator = hmm::Estimator::kMaximumLikelihood;
  train.max_iterations = 30;
  m.facial = hmm::TrainHmm(obs, train).model;
  m.vocal = synth::RemapVocalHmm(m.facial, obs, {table.values}, {}).vocal;
  m.feature_config = features::FeatureConfigToJson(features);
  m.feature_columns = table.columns;
  m.remap = "hard";
  // Reference image: a face-like blob with dark lips at the mean points.
  cv::Mat img(100, 120, CV_8UC3, cv::Scalar(90, 140, 200));
  const Eigen::RowVectorXd mean = m.face_space.mean_face();
  cv::line(img, cv::Point2d(50, mean(1)), cv::Point2d(70, mean(1)), cv::Scalar(40, 40, 120), 2);
  cv::line(img, cv::Point2d(50, mean(3)), cv::Point2d(70, mean(3)), cv::Scalar(40, 40, 120), 2);
  m.reference_png = video::EncodePng(img);
  m.reference_points.resize(3, 2);
  for (int p = 0; p < 3; ++p) m.reference_points.row(p) << mean(2 * p), mean(2 * p + 1);
  m.provenance = {{"test", "synthetic silence/tone recording"}};
  m.Validate();
  return m;
}

}  // namespace

std::vector<float> Recording(const std::vector<double>& segments, double base_hz) {
  std::vector<float> s;
  int tone = 0;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const auto n = static_cast<std::size_t>(std::lround(segments[k] * kRate));
    const double f0 = base_hz + 40.0 * tone;
    for (std::size_t i = 0; i < n; ++i) {
      double v = 0;
      if (k % 2 == 1)
        for (int h = 1; h <= 4; ++h)
          v += 0.3 / h * std::sin(2 * M_PI * f0 * h * static_cast<double>(i) / kRate);
      s.push_back(static_cast<float>(v));
    }
    tone += k % 2 == 1;
  }
  return s;
}

std::unique_ptr<audio::AudioSource> MemorySource(std::vector<float> samples, std::string name) {
  return std::make_unique<VectorSource>(std::move(samples), std::move(name));
}

const model::VoxfaceModel& TestModel() {
  static const model::VoxfaceModel model = Train(false);
  return model;
}

const model::VoxfaceModel& NormalizedTestModel() {
  static const model::VoxfaceModel model = Train(true);
  return model;
}

double LipGap(const Eigen::RowVectorXd& points) { return points(3) - points(1); }

}  // namespace vox::pipeline::testing
