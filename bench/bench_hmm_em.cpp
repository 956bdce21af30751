// One EM iteration (emission densities + E-step + M-step) and one Viterbi decode of a
// full-covariance Gaussian HMM at the size of the speed target: T = 100,000 frames, N = 24
// states, D = 20 dimensions, single thread (target <= 1 s per iteration; record in RESULTS.md).
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "hmm/gaussian_hmm.h"
#include "hmm/kmeans_init.h"
#include "hmm/reestimation.h"
#include "hmm/viterbi.h"

namespace {

constexpr int kFrames = 100000, kStates = 24, kDims = 20;

struct Problem {
  vox::hmm::GaussianHmm model;
  std::vector<Eigen::MatrixXd> data;
};

// Data sampled from a random sticky 24-state model; the benchmarked model is the k-means
// initialisation the trainer would start from (dense transitions: the worst case for the E-step).
const Problem& GetProblem() {
  static const Problem p = [] {
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g(0.0, 1.0);
    vox::hmm::GaussianHmm truth;
    truth.initial = Eigen::VectorXd::Constant(kStates, 1.0 / kStates);
    truth.transition = Eigen::MatrixXd::Constant(kStates, kStates, 0.1 / (kStates - 1));
    truth.transition.diagonal().setConstant(0.9);
    for (int i = 0; i < kStates; ++i) {
      Eigen::MatrixXd r = Eigen::MatrixXd::NullaryExpr(kDims, kDims, [&] { return g(rng); });
      truth.outputs.push_back({Eigen::VectorXd::NullaryExpr(kDims, [&] { return 3 * g(rng); }),
                               r * r.transpose() / kDims + Eigen::MatrixXd::Identity(kDims, kDims)});
    }
    Problem out;
    out.data = {vox::hmm::SampleHmm(truth, kFrames, 5).observations};
    vox::hmm::TrainOptions o;
    o.states = kStates;
    o.kmeans_iterations = 3;
    out.model = vox::hmm::InitialHmm(out.data, o);
    return out;
  }();
  return p;
}

void BM_EmIteration(benchmark::State& state) {
  const Problem& p = GetProblem();
  const bool entropic = state.range(0) != 0;
  std::vector<Eigen::MatrixXd> log_b(1);
  Eigen::MatrixXd scratch;
  vox::hmm::EStepStats stats;
  vox::hmm::ForwardBackwardScratch fb;
  vox::hmm::MStepOptions m;
  m.z = entropic ? 1.0 : 0.0;
  m.variance_floor = 1e-4;
  for (auto _ : state) {
    const vox::hmm::EmissionModel em(p.model);
    em.LogLikelihoods(p.data[0], log_b[0], scratch);
    vox::hmm::RunEStep(p.model, log_b, stats, fb);
    vox::hmm::GaussianHmm next = vox::hmm::MStep(p.model, stats, p.data, m);
    benchmark::DoNotOptimize(next.transition.data());
  }
  state.SetLabel(entropic ? "entropic M-step (Z=1)" : "ML M-step");
  state.counters["frames"] = kFrames;
}
BENCHMARK(BM_EmIteration)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_EmissionLogLikelihoods(benchmark::State& state) {
  const Problem& p = GetProblem();
  const vox::hmm::EmissionModel em(p.model);
  Eigen::MatrixXd log_b, scratch;
  for (auto _ : state) {
    em.LogLikelihoods(p.data[0], log_b, scratch);
    benchmark::DoNotOptimize(log_b.data());
  }
}
BENCHMARK(BM_EmissionLogLikelihoods)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Viterbi(benchmark::State& state) {
  const Problem& p = GetProblem();
  const Eigen::MatrixXd log_b = vox::hmm::EmissionModel(p.model).LogLikelihoods(p.data[0]);
  vox::hmm::ViterbiPath path;
  vox::hmm::ViterbiScratch scratch;
  for (auto _ : state) {
    vox::hmm::Viterbi(p.model.initial, p.model.transition, log_b, path, scratch);
    benchmark::DoNotOptimize(path.states.data());
  }
  state.SetLabel("decode only (emissions precomputed)");
}
BENCHMARK(BM_Viterbi)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
