// EM on several ranks (hmm/baum_welch.h with core/collective.h), the ranks threads of this
// process (support/thread_ranks.h): the model is the same bytes on 1, 2, 3 and 5 ranks, ML and
// entropic with trimming, and a run stopped after any iteration and resumed from its checkpoint
// ends with the model of a run that never stopped.
#include <cstring>
#include <map>
#include <optional>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/pack.h"
#include "hmm/baum_welch.h"
#include "hmm_test_util.h"
#include "support/thread_ranks.h"

namespace vox::hmm {
namespace {

std::vector<Eigen::MatrixXd> Sequences() {
  // Unequal lengths, so shards by frames differ from shards by count.
  std::vector<Eigen::MatrixXd> data;
  const GaussianHmm truth = testing::RandomHmm(3, 2, 31);
  for (int s = 0; s < 7; ++s) data.push_back(SampleHmm(truth, 40 + 35 * s, 500 + s).observations);
  return data;
}

// Every parameter's bits, so equal means byte-identical.
std::string Bytes(const GaussianHmm& m, const TrainingReport& r) {
  Packer p;
  p.Vector(m.initial);
  p.Matrix(m.transition);
  for (const Gaussian& g : m.outputs) {
    p.Vector(g.mean);
    p.Matrix(g.covariance);
  }
  for (const IterationRecord& it : r.history) {
    p.Double(it.log_posterior);
    p.Int(it.states);
  }
  return p.Take();
}

TrainOptions Entropic() {
  TrainOptions o;
  o.states = 6;  // over-complete: state and parameter trimming both happen
  o.max_iterations = 40;
  o.z.anneal_iterations = 10;
  return o;
}

TEST(DistributedEm, TheModelIsTheSameBytesOnAnyNumberOfRanks) {
  const std::vector<Eigen::MatrixXd> data = Sequences();
  for (const Estimator estimator : {Estimator::kEntropic, Estimator::kMaximumLikelihood}) {
    TrainOptions o = Entropic();
    o.estimator = estimator;
    const TrainResult alone = TrainHmm(data, o);
    if (estimator == Estimator::kEntropic) {
      int trims = 0;
      for (const IterationRecord& it : alone.report.history) trims += it.states_trimmed + it.parameters_trimmed;
      ASSERT_GT(trims, 0) << "the case should exercise trimming across ranks";
    }
    const std::string expected = Bytes(alone.model, alone.report);
    for (int ranks : {1, 2, 3, 5}) {
      const std::vector<std::string> got = vox::testing::RunOnThreadRanks(ranks, [&](const Collective& c) {
        const TrainResult r = TrainHmm(data, o, {}, c);
        return Bytes(r.model, r.report);
      });
      for (size_t k = 0; k < got.size(); ++k)
        EXPECT_TRUE(got[k] == expected) << EstimatorName(estimator) << ", rank " << k << " of " << ranks;
    }
  }
}

// Keeps the states in memory and stops the run (throws) after iteration `stop_after`.
class MemoryCheckpoint final : public EmCheckpoint {
 public:
  explicit MemoryCheckpoint(int stop_after) : stop_after_(stop_after) {}
  std::optional<EmState> Resume() override { return saved_; }
  void Save(const EmState& s) override {
    saved_ = s;
    ++saves_;
    if (s.next_iteration == stop_after_ + 1) throw Error("stopped");
  }
  int saves() const { return saves_; }
  void Disarm() { stop_after_ = -10; }

 private:
  int stop_after_;
  int saves_ = 0;
  std::optional<EmState> saved_;
};

TEST(DistributedEm, AResumedRunEndsWithTheUninterruptedModel) {
  const std::vector<Eigen::MatrixXd> data = Sequences();
  const TrainOptions o = Entropic();
  const TrainResult through = TrainHmm(data, o);
  const std::string expected = Bytes(through.model, through.report);
  // Stopped while annealing, at a trimming iteration and near the end.
  for (int stop : {0, 3, 12, static_cast<int>(through.report.history.size()) - 3}) {
    MemoryCheckpoint checkpoint(stop);
    EXPECT_THROW(TrainHmm(data, o, {}, SingleProcess(), &checkpoint), Error);
    checkpoint.Disarm();
    std::vector<int> seen;
    const TrainResult resumed =
        TrainHmm(data, o, [&](const IterationRecord& it) { seen.push_back(it.iteration); }, SingleProcess(), &checkpoint);
    EXPECT_TRUE(Bytes(resumed.model, resumed.report) == expected) << "stopped after iteration " << stop;
    ASSERT_FALSE(seen.empty());
    EXPECT_EQ(seen.front(), stop + 1) << "the resumed run starts where the stopped one ended";
  }
}

}  // namespace
}  // namespace vox::hmm
