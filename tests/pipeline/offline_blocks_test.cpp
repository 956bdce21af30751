// Offline `animate` block by block (issue 24: one runtime, memory flat in the input's length):
// the window Run decodes over (kOfflineLag past each frame) against the whole-utterance result
// (the same back half with a lag past the input's end, which stream_test.cpp and the fixed-lag
// tests check against ForwardBackward, Viterbi and eq. 3 over everything); RunBlocks' blocks in
// order, once each; and the controls computed block by block equal to those of the whole.
#include <gtest/gtest.h>

#include <vector>

#include "controls/block_controls.h"
#include "controls/controls.h"
#include "pipeline/animate_test_util.h"
#include "runtime/animate.h"
#include "runtime/motion_decoder.h"

namespace vox::pipeline {
namespace {

using testing::MemorySource;
using testing::Recording;
using testing::TestModel;

// 96 s of tones and silences: 2400 frames, past one window (kOfflineLag + kOfflineBlock).
std::vector<float> LongRecording() {
  std::vector<double> segments;
  for (int k = 0; k < 60; ++k) segments.push_back(0.4 + 0.2 * (k % 5) + 0.1 * (k % 3));
  return Recording(segments, 150);
}

struct Blocks final : runtime::AnimationSink {
  runtime::Animation head;
  std::int64_t frames = -1;
  std::vector<runtime::MotionBlock> blocks;
  bool ended = false;
  void Begin(const runtime::Animation& h, std::int64_t n) override {
    head = h;
    frames = n;
  }
  void Block(const runtime::MotionBlock& b) override { blocks.push_back(b); }
  void End() override { ended = true; }
};

TEST(OfflineBlocks, TheWindowGivesTheWholeUtterancesMotion) {
  const std::vector<float> audio = LongRecording();
  for (bool soft : {true, false}) {
    runtime::AnimateOptions o;
    o.soft = soft;
    const runtime::Animator animator(TestModel(), o);
    auto source = MemorySource(audio);
    const runtime::Animation a = animator.Run(*source);
    ASSERT_GT(a.frames(), runtime::kOfflineLag + runtime::kOfflineBlock);
    // The whole utterance in one window: every frame decided at the end.
    auto again = MemorySource(audio);
    runtime::AnimateScratch s;
    animator.Emissions(animator.Features(*again), s);
    std::vector<runtime::MotionBlock> whole;
    runtime::MotionDecoder d(animator, {.lag = 1'000'000, .block = 1}, "whole",
                             [&](const runtime::MotionBlock& b) { whole.push_back(b); });
    const Eigen::MatrixXd rows = s.log_b.transpose();
    for (Eigen::Index t = 0; t < rows.cols(); ++t) d.Push(rows.col(t).data());
    d.Finish();
    ASSERT_EQ(whole.size(), 1u);
    ASSERT_EQ(whole[0].size(), a.frames());
    int differing_states = 0;
    for (int t = 0; t < a.frames(); ++t) differing_states += whole[0].states[static_cast<std::size_t>(t)] != a.states[static_cast<std::size_t>(t)];
    EXPECT_EQ(differing_states, 0) << "soft " << soft;
    EXPECT_LT((whole[0].points - a.points).cwiseAbs().maxCoeff(), 1e-9) << "soft " << soft;
    EXPECT_LT((whole[0].confidence - a.confidence).cwiseAbs().maxCoeff(), 1e-9) << "soft " << soft;
  }
}

TEST(OfflineBlocks, RunBlocksHandsEveryFrameOverOnceInOrder) {
  const std::vector<float> audio = LongRecording();
  const runtime::Animator animator(TestModel(), {});
  auto source = MemorySource(audio);
  Blocks b;
  animator.RunBlocks(*source, b);
  ASSERT_GT(b.frames, runtime::kOfflineLag + runtime::kOfflineBlock);
  EXPECT_TRUE(b.ended);
  EXPECT_TRUE(b.head.points.size() == 0 && b.head.states.empty());
  EXPECT_EQ(b.head.energy.size() == 0 || b.head.energy.size() == b.frames, true);
  EXPECT_EQ(b.head.samples, static_cast<std::int64_t>(audio.size()));
  std::int64_t next = 0;
  for (const runtime::MotionBlock& k : b.blocks) {
    EXPECT_EQ(k.first, next);
    EXPECT_LE(k.size(), runtime::kOfflineLag + runtime::kOfflineBlock);
    EXPECT_EQ(k.points.rows(), k.size());
    next += k.size();
  }
  EXPECT_EQ(next, b.frames);
  EXPECT_GE(b.blocks.size(), 2u);
}

TEST(OfflineBlocks, ControlsBlockByBlockAreTheWholesControls) {
  const std::vector<float> audio = LongRecording();
  const runtime::Animator animator(TestModel(), {});
  auto source = MemorySource(audio);
  const runtime::Animation a = animator.Run(*source);
  controls::ControlOptions options;
  options.voicing.silence_energy = a.silence_energy;
  const controls::VoiceEvidence voice(a.energy, a.periodicity);
  const controls::Controls whole = controls::ComputeControls(TestModel(), a.points, voice, 25, options, 0);
  const controls::BlockControls blocks(TestModel(), voice, a.frames(), options);
  std::vector<controls::MouthShape> shapes;
  for (Eigen::Index t0 = 0; t0 < a.frames(); t0 += 37) {
    const Eigen::Index n = std::min<Eigen::Index>(37, a.frames() - t0);
    const controls::Controls c = blocks.Block(a.points.middleRows(t0, n), t0, controls::kAllControls);
    EXPECT_EQ(c.blendshapes, whole.blendshapes.middleRows(t0, n)) << t0;
    EXPECT_EQ(c.visemes, whole.visemes.middleRows(t0, n)) << t0;
    EXPECT_EQ(c.opening, whole.opening.segment(t0, n)) << t0;
    EXPECT_EQ(c.voiced, whole.voiced.segment(t0, n)) << t0;
    ASSERT_EQ(c.action_unit_values.cols(), whole.action_unit_values.cols());
    if (c.action_unit_values.size() > 0) {  // the test face has no eye corners: no action units
      EXPECT_LT((c.action_unit_values - whole.action_unit_values.middleRows(t0, n)).cwiseAbs().maxCoeff(), 1e-12);
    }
    EXPECT_TRUE(c.cues.empty());
    shapes.insert(shapes.end(), c.shapes.begin(), c.shapes.end());
  }
  EXPECT_EQ(shapes, whole.shapes);
  const std::vector<controls::MouthCue> cues = controls::TimedCues(shapes, 25, options.cues, 0);
  ASSERT_EQ(cues.size(), whole.cues.size());
  for (std::size_t i = 0; i < cues.size(); ++i) {
    EXPECT_EQ(cues[i].shape, whole.cues[i].shape);
    EXPECT_EQ(cues[i].start, whole.cues[i].start);
  }
}

}  // namespace
}  // namespace vox::pipeline
