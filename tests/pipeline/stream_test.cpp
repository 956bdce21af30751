// The live runtime (runtime/stream.h) against offline `animate`: with a lag past the input's
// end it is the offline result (running normalisation, no phonetic stream); any chunk sizes
// give the same frames; every frame is delivered once, in order, within its stated look-ahead.
#include "runtime/stream.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "controls/frame_controls.h"
#include "core/error.h"
#include "model/voxface_model.h"
#include "pipeline/animate_test_util.h"

namespace vox::pipeline {
namespace {

namespace fs = std::filesystem;
using testing::MemorySource;
using testing::Recording;
using testing::TestModel;

struct Delivered {
  std::vector<runtime::StreamFrame> frames;
  std::vector<std::int64_t> pushed;  // samples pushed when each frame came
};

Delivered Stream(const runtime::Animator& animator, const std::vector<float>& samples, runtime::StreamOptions o,
                 std::size_t chunk, double* lookahead = nullptr) {
  Delivered d;
  runtime::AnimationStream s(animator, o, [&](const runtime::StreamFrame& f) {
    d.frames.push_back(f);
    d.pushed.push_back(-1);
  });
  std::int64_t pushed = 0;
  for (std::size_t i = 0; i < samples.size(); i += chunk) {
    const std::size_t n = std::min(chunk, samples.size() - i);
    const std::size_t before = d.frames.size();
    s.Push(samples.data() + i, n);
    pushed += static_cast<std::int64_t>(n);
    for (std::size_t k = before; k < d.frames.size(); ++k) d.pushed[k] = pushed;
  }
  s.Finish();
  if (lookahead) *lookahead = s.lookahead_seconds();
  return d;
}

runtime::AnimateOptions Offline(bool soft) {
  runtime::AnimateOptions o;
  o.soft = soft;
  o.running_normalization = true;
  o.phonetic = false;
  return o;
}

TEST(Stream, ALagPastTheEndIsOfflineAnimate) {
  const std::vector<float> audio = Recording({0.5, 0.9, 0.4, 0.7, 0.5}, 170);
  for (bool soft : {true, false})
  for (const model::VoxfaceModel* model : {&TestModel(), &testing::NormalizedTestModel()}) {
    const runtime::Animator animator = runtime::StreamingAnimator(*model, Offline(soft));
    auto source = MemorySource(audio);
    const runtime::Animation a = animator.Run(*source);
    const Delivered d = Stream(animator, audio, {.lag = 100000, .block = 1}, 4096);
    ASSERT_EQ(static_cast<int>(d.frames.size()), a.frames());
    for (int t = 0; t < a.frames(); ++t) {
      const runtime::StreamFrame& f = d.frames[static_cast<std::size_t>(t)];
      EXPECT_EQ(f.index, t);
      EXPECT_EQ(f.state, a.states[static_cast<std::size_t>(t)]) << t;
      EXPECT_NEAR(f.confidence, a.confidence(t), 1e-9) << t;
      EXPECT_LT((f.points - a.points.row(t)).cwiseAbs().maxCoeff(), 1e-8) << "soft " << soft << " frame " << t;
      if (a.energy.size()) {
        EXPECT_NEAR(f.energy.front(), a.energy(t), 1e-12);
      }
      if (a.periodicity.size()) {
        EXPECT_NEAR(f.periodicity.front(), a.periodicity(t), 1e-12);
      }
    }
  }
}

TEST(Stream, AnyChunkSizeGivesTheSameFrames) {
  const std::vector<float> audio = Recording({0.3, 0.6, 0.3}, 200);
  const runtime::Animator animator = runtime::StreamingAnimator(TestModel(), {});
  const Delivered ref = Stream(animator, audio, {}, 1);
  for (std::size_t chunk : {7u, 160u, 641u, 16000u, 100000u}) {
    const Delivered d = Stream(animator, audio, {}, chunk);
    ASSERT_EQ(d.frames.size(), ref.frames.size()) << chunk;
    for (std::size_t t = 0; t < d.frames.size(); ++t) {
      EXPECT_EQ(d.frames[t].state, ref.frames[t].state);
      EXPECT_EQ(d.frames[t].points, ref.frames[t].points) << "chunk " << chunk << " frame " << t;
    }
  }
}

TEST(Stream, EachFrameLeavesOnceInOrderWithinItsLookahead) {
  const std::vector<float> audio = Recording({0.5, 1.0, 0.5}, 180);  // 2 s, 50 frames
  const runtime::Animator animator = runtime::StreamingAnimator(TestModel(), {});
  for (int lag : {0, 1, 3}) {
    double lookahead = 0;
    const Delivered d = Stream(animator, audio, {.lag = lag}, 16, &lookahead);  // 1 ms pieces
    ASSERT_EQ(d.frames.size(), 50u);
    int early = 0;
    for (std::size_t t = 0; t < d.frames.size(); ++t) {
      EXPECT_EQ(d.frames[t].index, static_cast<std::int64_t>(t));
      if (d.pushed[t] < 0) continue;  // delivered by Finish
      ++early;
      // Never later than the stated look-ahead (one 1 ms piece of slack), nor before the lag.
      const double lead = static_cast<double>(d.pushed[t]) / testing::kRate - static_cast<double>(t) / 25.0;
      EXPECT_LE(lead, lookahead + 0.001 + 1e-9) << "lag " << lag << " frame " << t;
      EXPECT_GE(lead, lag / 25.0) << "lag " << lag << " frame " << t;
    }
    EXPECT_GE(early, 50 - lag - 3) << "lag " << lag;  // only the last few wait for the end
    EXPECT_NEAR(lookahead - lag / 25.0, runtime::FeatureLookahead(animator.feature_options(), testing::kRate), 1e-9);
  }
}

TEST(Stream, FrameControlsWithTheWholeInputInViewAreTheOfflineControls) {
  // History and look-ahead spanning the input: each frame's controls are ComputeControls'.
  const std::vector<float> audio = Recording({0.5, 0.9, 0.4, 0.7, 0.5}, 170);
  const runtime::Animator animator(TestModel(), {});
  auto source = MemorySource(audio);
  const runtime::Animation a = animator.Run(*source);
  ASSERT_GT(a.energy.size(), 0);
  controls::FrameControlOptions o;
  o.controls.voicing.silence_energy = a.silence_energy;
  const controls::Controls c = controls::ComputeControls(TestModel(), a.points, {a.energy, a.periodicity}, 25,
                                                         o.controls);
  controls::FrameControls live(TestModel(), o);
  for (int t = 0; t < a.frames(); ++t) {
    const auto n = static_cast<std::size_t>(a.frames() - t);
    std::vector<double> e(a.energy.data() + t, a.energy.data() + a.frames());
    std::vector<double> p(a.periodicity.data() + t, a.periodicity.data() + a.frames());
    ASSERT_EQ(e.size(), n);
    const controls::FrameControlValues& v = live.Next(a.points.row(t), e, p);
    EXPECT_LT((v.blendshapes - c.blendshapes.row(t)).cwiseAbs().maxCoeff(), 1e-12) << t;
    EXPECT_LT((v.visemes - c.visemes.row(t)).cwiseAbs().maxCoeff(), 1e-12) << t;
    EXPECT_NEAR(v.voiced, c.voiced(t), 1e-12) << t;
    EXPECT_NEAR(v.opening, c.opening(t), 1e-12) << t;
    EXPECT_EQ(v.shape, controls::MouthShapeLetter(c.shapes[static_cast<std::size_t>(t)])) << t;
  }
}

TEST(Stream, BadUseIsAnError) {
  const runtime::Animator animator = runtime::StreamingAnimator(TestModel(), {});
  runtime::AnimationStream s(animator, {}, {});
  const std::vector<float> brief(100, 0.1f);
  s.Push(brief.data(), brief.size());
  EXPECT_THROW(s.Finish(), Error);  // 6 ms: shorter than one frame
  EXPECT_THROW(s.Push(brief.data(), brief.size()), Error);
  runtime::AnimateOptions adapt;
  adapt.adapt = true;
  EXPECT_THROW(runtime::StreamingAnimator(TestModel(), adapt), OptionError);
  EXPECT_THROW(runtime::AnimationStream(animator, {.lag = -1}, {}), OptionError);
  runtime::AnimationStream nan(animator, {}, {});
  const float bad[2] = {0.1f, std::numeric_limits<float>::quiet_NaN()};
  EXPECT_THROW(nan.Push(bad, 2), Error);
}

TEST(Stream, TheDefaultModelsLookaheadIsUnder120Ms) {
  const model::VoxfaceModel model = model::LoadModel(fs::path(VOX_SOURCE_DIR) / "models/default.vxf");
  const runtime::Animator animator = runtime::StreamingAnimator(model, {});
  runtime::AnimationStream s(animator, {}, {});
  EXPECT_LE(s.lookahead_seconds(), 0.120);
  RecordProperty("lookahead_ms", std::to_string(1000 * s.lookahead_seconds()));
  EXPECT_GT(s.lookahead_seconds(), 0.040);  // at least the lag's frame
}

}  // namespace
}  // namespace vox::pipeline
