// Hard-sequence trajectory solve (TR-98-20 eq. 3, algorithms.md §3.3) at D = 20 — the paper's
// 20-D face vector (5 points, x/y, plus velocities make 40-D Gaussians) — over T = 10⁴..10⁶.
// Must be linear in T and ≤ 2 s at T = 10⁶ (bench/RESULTS.md). Single thread.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "synth/trajectory_solver.h"

namespace {

constexpr int kDim = 20;
constexpr int kStates = 24;

std::vector<vox::synth::PosVelGaussian> MakeStates() {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<vox::synth::PosVelGaussian> states;
  for (int i = 0; i < kStates; ++i) {
    Eigen::MatrixXd b(2 * kDim, 2 * kDim);
    for (Eigen::Index r = 0; r < b.rows(); ++r)
      for (Eigen::Index c = 0; c < b.cols(); ++c) b(r, c) = n(rng);
    vox::synth::PosVelGaussian g;
    g.mean = Eigen::VectorXd::NullaryExpr(2 * kDim, [&] { return n(rng); });
    g.covariance = b * b.transpose() / (2.0 * kDim) +
                   0.1 * Eigen::MatrixXd::Identity(2 * kDim, 2 * kDim);
    states.push_back(g);
  }
  return states;
}

// A random walk with geometric dwells (mean 4 frames), like a Viterbi path of a sparse HMM.
std::vector<int> MakeSequence(int frames) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> next(0, kStates - 1);
  std::bernoulli_distribution leave(0.25);
  std::vector<int> seq(static_cast<size_t>(frames));
  int s = 0;
  for (int& v : seq) {
    if (leave(rng)) s = next(rng);
    v = s;
  }
  return seq;
}

void BM_TrajectoryHardD20(benchmark::State& state) {
  const int frames = static_cast<int>(state.range(0));
  const vox::synth::TrajectorySynthesizer synth(MakeStates());
  const std::vector<int> seq = MakeSequence(frames);
  vox::synth::TrajectoryScratch scratch;
  Eigen::MatrixXd y;
  synth.Run(seq, scratch, y);  // warm-up sizes every buffer; timed runs allocate nothing
  for (auto _ : state) {
    synth.Run(seq, scratch, y);
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
  }
  state.SetComplexityN(frames);
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_TrajectoryHardD20)
    ->Arg(10'000)
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

}  // namespace

BENCHMARK_MAIN();
