// Speed of `voxface animate` without decoding (issue 5 target: one hour of audio at >= 1000x real
// time on one core, i.e. <= 3.6 s, within 300 MB peak memory): features at 25 fps from an
// in-memory source, vocal-HMM emissions, Viterbi, forward-backward (confidence), the eq. 3
// trajectory and the PCA back-projection. The model has the project's sizes: 24 states, 25 points
// with 10 PCA components (20-dim facial outputs), the training feature set (RASTA-PLP + LPC
// cepstra + energy with deltas). Counters: x_realtime (audio seconds per CPU second) and
// peak_rss_mb (getrusage high-water mark of the whole process).
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "features/feature_config_json.h"
#include "features/feature_pipeline.h"
#include "hmm/gaussian.h"
#include "runtime/animate.h"
#include "pipeline/clip_data.h"

namespace vox::runtime {
namespace {

constexpr int kRate = 16000;
constexpr int kStates = 24;

// 20 s of speech-like sound (harmonic tones with gliding pitch and syllable-rate envelopes,
// separated by digital silence), looped to any length.
const std::vector<float>& Loop() {
  static const std::vector<float> loop = [] {
    std::vector<float> x(20 * kRate);
    double phase = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double t = static_cast<double>(i) / kRate;
      const double syllable = std::sin(std::numbers::pi * 4 * t);  // 4 syllables/s
      const double f0 = 120 + 30 * std::sin(2 * std::numbers::pi * 0.7 * t);
      phase += 2 * std::numbers::pi * f0 / kRate;
      double v = 0;
      for (int h = 1; h <= 5; ++h) v += std::sin(h * phase) / h;
      const bool pause = std::fmod(t, 5.0) > 4.2;
      x[i] = pause ? 0.0f : static_cast<float>(0.25 * syllable * syllable * v);
    }
    return x;
  }();
  return loop;
}

class LoopSource : public audio::AudioSource {
 public:
  explicit LoopSource(int64_t samples) : left_(samples) {}
  int sample_rate() const override { return kRate; }
  int source_rate() const override { return kRate; }
  int source_channels() const override { return 1; }
  const std::string& name() const override { return name_; }
  std::size_t Read(float* out, std::size_t max) override {
    const std::vector<float>& loop = Loop();
    std::size_t n = 0;
    while (n < max && left_ > 0) {
      const std::size_t k = std::min({max - n, loop.size() - pos_, static_cast<std::size_t>(left_)});
      std::copy_n(loop.begin() + static_cast<std::ptrdiff_t>(pos_), k, out + n);
      n += k, pos_ = (pos_ + k) % loop.size(), left_ -= static_cast<int64_t>(k);
    }
    return n;
  }

 private:
  int64_t left_;
  std::size_t pos_ = 0;
  std::string name_ = "loop";
};

// A model of realistic sizes: a random sticky facial HMM in 20 dims and vocal outputs fitted to
// 60 s of the loop's features along a cyclic state path (any PD audio Gaussians near the data
// would do; these keep forward-backward in its fast scaled form as real models do).
model::VoxfaceModel MakeModel() {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0, 1);
  model::VoxfaceModel m;
  std::vector<std::string> names;
  // Not "p" + std::to_string(p): GCC 12 warns a false -Wrestrict on that (PR 105651).
  for (int p = 0; p < 25; ++p) names.push_back(std::string(1, 'p').append(std::to_string(p)));
  Eigen::MatrixXd clip(500, 50);
  for (Eigen::Index t = 0; t < clip.rows(); ++t)
    for (Eigen::Index c = 0; c < 50; ++c) clip(t, c) = 100 + c + g(rng) * (1 + (c % 7));
  face::PcaOptions pca;
  pca.max_components = 10;
  m.face_space = face::FaceSpace::Fit({clip}, names, pca);
  const int d = 2 * m.face_space.components();
  m.facial.initial = Eigen::VectorXd::Constant(kStates, 1.0 / kStates);
  m.facial.transition = Eigen::MatrixXd::Constant(kStates, kStates, 0.1 / (kStates - 1));
  m.facial.transition.diagonal().setConstant(0.9);
  for (int i = 0; i < kStates; ++i) {
    const Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(d, d, [&] { return 0.3 * g(rng); });
    m.facial.outputs.push_back({Eigen::VectorXd::NullaryExpr(d, [&] { return 3 * g(rng); }),
                                a * a.transpose() + Eigen::MatrixXd::Identity(d, d)});
  }
  features::FeaturePipelineOptions features = pipeline::DefaultVocalFeatures();
  features::FeatureTable table;
  LoopSource source(60 * kRate);
  features::ExtractFeatures(source, features, &table);
  std::vector<int> path(static_cast<std::size_t>(table.values.rows()));
  for (std::size_t t = 0; t < path.size(); ++t) path[t] = static_cast<int>(t / 10) % kStates;
  hmm::GaussianFitOptions fit;
  fit.variance_floor = 1e-3;
  m.vocal.initial = m.facial.initial;
  m.vocal.transition = m.facial.transition;
  m.vocal.outputs = hmm::FitGaussiansFromPaths({table.values}, {path}, kStates, fit);
  m.feature_config = features::FeatureConfigToJson(features);
  m.feature_columns = table.columns;
  m.Validate();
  return m;
}

double PeakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

void BM_Animate(benchmark::State& state) {
  static const model::VoxfaceModel model = MakeModel();
  const int64_t seconds = state.range(0);
  AnimateOptions options;
  options.soft = state.range(1) != 0;
  const Animator animator(model, options);
  int64_t frames = 0;
  for (auto _ : state) {
    LoopSource source(seconds * kRate);
    const Animation a = animator.Run(source);
    frames = a.frames();
    benchmark::DoNotOptimize(a.points.data());
  }
  state.counters["frames"] = static_cast<double>(frames);
  state.counters["x_realtime"] = benchmark::Counter(static_cast<double>(seconds) *
                                                    static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
  state.counters["peak_rss_mb"] = PeakRssMb();
}
BENCHMARK(BM_Animate)->Args({60, 0})->Args({3600, 0})->Args({3600, 1})->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace vox::runtime

BENCHMARK_MAIN();
