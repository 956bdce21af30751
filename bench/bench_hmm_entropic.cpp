// Cost of one entropic MAP M-step row (algorithms.md §1.4): a 24-cell transition row as an
// entropic HMM sees it (a few strong successors, a tail of weak ones, some extinct cells), in
// the well-supported all-W_{-1} regime and in the weak-evidence W_0 regime of a rarely visited
// state. Single-threaded.
#include <random>

#include <benchmark/benchmark.h>

#include "hmm/entropic_map.h"

namespace {

// Deterministic row: expected counts decaying geometrically, every fifth cell extinct.
Eigen::VectorXd TypicalRow(double visits) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(0.5, 1.5);
  Eigen::VectorXd omega(24);
  for (int i = 0; i < 24; ++i) omega(i) = i % 5 == 4 ? 0.0 : std::pow(0.6, i) * jitter(rng);
  return omega * (visits / omega.sum());
}

// Argument: expected visits of the state, in tenths (Google Benchmark arguments are integers).
void BM_EntropicMapRow24(benchmark::State& state) {
  const Eigen::VectorXd omega = TypicalRow(double(state.range(0)) / 10.0);
  vox::hmm::EntropicMapResult r;
  for (auto _ : state) {
    r = vox::hmm::EntropicMap(omega, 1.0);
    benchmark::DoNotOptimize(r.theta.data());
  }
  state.counters["root_evals"] = r.iterations;
  state.counters["w0_cell"] = r.w0_cell;
}
// 500 visits: a well-used state (all W_{-1}); 5: a modest one; 0.5: a rarely visited state
// whose top cell sits on W_0 (§1.3).
BENCHMARK(BM_EntropicMapRow24)->ArgName("visits_x10")->Arg(5000)->Arg(50)->Arg(5);

}  // namespace

BENCHMARK_MAIN();
