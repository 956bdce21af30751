// voxface::Animator, Stream and Motion: file and buffer agree, a pushed stream equals the batch
// result frame for frame, and the accessors keep to their bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "api/api_test_util.h"

namespace voxface {
namespace {

const Animator& DefaultAnimator() {
  static const Animator animator(Model::Default());
  return animator;
}

TEST(ApiAnimate, BufferFramesAndFiniteValues) {
  const std::vector<float> audio = testing::Tone(16000, 1, 1.0);
  const Motion m = DefaultAnimator().Animate(audio.data(), audio.size(), 16000);
  EXPECT_NEAR(m.frames(), 25, 1);
  EXPECT_EQ(m.point_count(), 68);
  EXPECT_EQ(m.point_names(), Model::Default().point_names());
  EXPECT_EQ(m.components(), Model::Default().components());
  EXPECT_EQ(m.sample_rate(), 16000);
  EXPECT_EQ(m.samples(), 16000);
  const std::vector<double> p = m.points();
  ASSERT_EQ(p.size(), static_cast<std::size_t>(m.frames() * 68 * 2));
  EXPECT_TRUE(std::all_of(p.begin(), p.end(), [](double v) { return std::isfinite(v); }));
  for (int t = 0; t < m.frames(); ++t) {
    EXPECT_DOUBLE_EQ(m.time(t), t / 25.0);
    EXPECT_GE(m.confidence(t), 0.0);
    EXPECT_LE(m.confidence(t), 1.0);
    EXPECT_GE(m.state(t), 0);
    EXPECT_LT(m.state(t), Model::Default().states());
  }
}

TEST(ApiAnimate, FileAndStereoBufferAt44kAgree) {
  const std::vector<float> stereo = testing::Tone(44100, 2, 1.2);
  const auto wav = testing::Scratch() / "tone_44k_stereo.wav";
  testing::WriteFloatWav(wav, stereo, 44100, 2);
  const Motion file = DefaultAnimator().AnimateFile(wav.string());
  const Motion buffer = DefaultAnimator().Animate(stereo.data(), stereo.size(), 44100, 2);
  EXPECT_NEAR(file.frames(), 30, 1);
  EXPECT_LT(testing::MaxPointDiff(file, buffer), 1e-9);
  EXPECT_EQ(file.states(), buffer.states());
  // The same tone at 16 kHz mono: resampling changes the features a little, not the motion.
  const std::vector<float> mono = testing::Tone(16000, 1, 1.2);
  const Motion native = DefaultAnimator().Animate(mono.data(), mono.size(), 16000, 1);
  EXPECT_LT(testing::MaxPointDiff(native, buffer), 0.5);
}

TEST(ApiAnimate, AStreamWithALagPastTheEndEqualsAnimateWithTheRunningNormalisation) {
  // At the analysis rate (a stream's resampler is a low-delay one, not Animate's), in stereo.
  const std::vector<float> stereo = testing::Tone(16000, 2, 1.0);
  AnimateOptions o;
  o.running_normalization = true;
  o.phonetic = false;
  const Animator offline(Model::Default(), o);
  std::vector<Frame> frames;
  std::vector<std::vector<double>> rows;
  Stream stream = DefaultAnimator().Start(16000, 2, [&](const Frame& f) {
    frames.push_back(f);
    rows.emplace_back(f.points, f.points + 2 * f.point_count);
    EXPECT_EQ(f.blendshape_count, 52);
    EXPECT_EQ(f.viseme_count, 15);
  }, {.lag = 100000});
  // Uneven pieces (whole stereo frames each), as an audio callback delivers them.
  std::size_t at = 0;
  for (std::size_t piece = 2; at < stereo.size(); piece = piece * 3 % 4099 * 2) {
    const std::size_t n = std::min(piece, stereo.size() - at);
    stream.Push(stereo.data() + at, n);
    at += n;
  }
  EXPECT_TRUE(frames.empty());  // the lag reaches past the end: all at Finish
  const Motion streamed = stream.Finish();
  const Motion batch = offline.Animate(stereo.data(), stereo.size(), 16000, 2);
  ASSERT_EQ(static_cast<int>(frames.size()), batch.frames());
  ASSERT_EQ(streamed.frames(), batch.frames());
  EXPECT_LT(testing::MaxPointDiff(streamed, batch), 1e-6);
  for (int t = 0; t < batch.frames(); ++t) {
    EXPECT_EQ(frames[t].index, t);
    EXPECT_DOUBLE_EQ(frames[t].time, batch.time(t));
    EXPECT_EQ(frames[t].state, batch.state(t));
    EXPECT_NEAR(frames[t].confidence, batch.confidence(t), 1e-9);
    ASSERT_EQ(frames[t].point_count, 68);
    for (int p = 0; p < 68; ++p) {
      EXPECT_NEAR(rows[t][2 * p], batch.x(t, p), 1e-6);
      EXPECT_NEAR(rows[t][2 * p + 1], batch.y(t, p), 1e-6);
    }
  }
  EXPECT_EQ(streamed.mouth_shapes(), batch.mouth_shapes());
  EXPECT_THROW(stream.Push(stereo.data(), 2), Error);
  EXPECT_THROW(stream.Finish(), Error);
  // At 44.1 kHz the stream's resampler differs from Animate's, not the motion.
  const std::vector<float> cd = testing::Tone(44100, 2, 1.0);
  Stream resampled = DefaultAnimator().Start(44100, 2, {}, {.lag = 100000});
  resampled.Push(cd.data(), cd.size());
  const Motion a = resampled.Finish(), b = offline.Animate(cd.data(), cd.size(), 44100, 2);
  ASSERT_EQ(a.frames(), b.frames());
  EXPECT_LT(testing::MaxPointDiff(a, b), 0.5);
}

TEST(ApiAnimate, AStreamDeliversFramesAsTheAudioArrives) {
  const std::vector<float> mono = testing::Tone(16000, 1, 2.0);
  std::vector<double> lead;
  Stream stream = DefaultAnimator().Start(16000, 1, [&](const Frame& f) { lead.push_back(f.audio_seconds - f.time); },
                                          {.keep_motion = false});
  for (std::size_t at = 0; at < mono.size(); at += 160) stream.Push(mono.data() + at, std::min<std::size_t>(160, mono.size() - at));
  const std::size_t before_finish = lead.size();
  EXPECT_GE(before_finish, 45u);  // of 50: only the last frames wait for Finish
  EXPECT_LE(stream.lookahead_seconds(), 0.120);
  for (std::size_t t = 0; t < before_finish; ++t) EXPECT_LE(lead[t], stream.lookahead_seconds() + 0.010 + 1e-9) << t;
  EXPECT_EQ(stream.Finish().frames(), 0);  // keep_motion false
  EXPECT_EQ(lead.size(), 50u);
}

TEST(ApiAnimate, AStreamsCallbackErrorLeavesPushAsThrown) {
  struct Mine {};
  const std::vector<float> mono = testing::Tone(16000, 1, 1.0);
  Stream stream = DefaultAnimator().Start(16000, 1, [&](const Frame&) { throw Mine{}; });
  EXPECT_THROW(stream.Push(mono.data(), mono.size()), Mine);
  EXPECT_THROW(stream.Push(mono.data(), mono.size()), Error);
  AnimateOptions adapt;
  adapt.adapt = true;
  EXPECT_THROW(Animator(Model::Default(), adapt).Start(16000, 1, {}), UsageError);
}

TEST(ApiAnimate, StreamRejectsABadRateAtStart) {
  EXPECT_THROW(DefaultAnimator().Start(0, 1, {}), Error);
  EXPECT_THROW(DefaultAnimator().Start(16000, 0, {}), Error);
}

TEST(ApiAnimate, MotionAccessorsKeepToTheirBounds) {
  const std::vector<float> audio = testing::Tone(16000, 1, 0.5);
  const Motion m = DefaultAnimator().Animate(audio.data(), audio.size(), 16000);
  const int T = m.frames(), K = m.components();
  const std::vector<double> p = m.points(), c = m.coefficients();
  EXPECT_EQ(m.x(T - 1, 67), p[((T - 1) * 68 + 67) * 2]);
  EXPECT_EQ(m.y(T - 1, 67), p[((T - 1) * 68 + 67) * 2 + 1]);
  EXPECT_EQ(m.coefficient(T - 1, K - 1), c[(T - 1) * K + K - 1]);
  EXPECT_EQ(m.confidences().size(), static_cast<std::size_t>(T));
  EXPECT_THROW(m.x(T, 0), Error);
  EXPECT_THROW(m.y(-1, 0), Error);
  EXPECT_THROW(m.x(0, 68), Error);
  EXPECT_THROW(m.state(T), Error);
  EXPECT_THROW(m.confidence(-1), Error);
  EXPECT_THROW(m.coefficient(0, K), Error);
  try {
    m.state(T);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(T)), std::string::npos) << e.what();
  }
  // Copies are deep, moves leave an empty motion.
  Motion copy = m;
  EXPECT_EQ(copy.points(), p);
  Motion moved = std::move(copy);
  EXPECT_EQ(moved.frames(), T);
  EXPECT_EQ(Motion().frames(), 0);
}

TEST(ApiAnimate, OptionsChangeTheMotionAndAreChecked) {
  const std::vector<float> audio = testing::Tone(16000, 1, 1.0);
  const Motion plain = DefaultAnimator().Animate(audio.data(), audio.size(), 16000);
  const Motion hard = Animator(Model::Default(), {.soft = false}).Animate(audio.data(), audio.size(), 16000);
  const Motion loud = Animator(Model::Default(), {.gain = 2.0}).Animate(audio.data(), audio.size(), 16000);
  EXPECT_TRUE(AnimateOptions{}.soft);  // the posterior-weighted path is the default
  EXPECT_GT(testing::MaxPointDiff(plain, hard), 0.0);
  EXPECT_GT(testing::MaxPointDiff(plain, loud), 0.0);
  EXPECT_THROW(Animator(Model::Default(), {.gain = 0.0}), Error);
  EXPECT_THROW(Animator(Model::Default(), {.velocity_weight = -1.0}), Error);
}

TEST(ApiAnimate, BadInputNamesTheSource) {
  const std::vector<float> audio = testing::Tone(16000, 1, 0.01);
  for (auto* body : {+[](const std::vector<float>& a) { DefaultAnimator().Animate(a.data(), a.size(), 16000, 1, "tiny"); },
                     +[](const std::vector<float>& a) { DefaultAnimator().Animate(a.data(), 0, 16000, 1, "tiny"); },
                     +[](const std::vector<float>& a) { DefaultAnimator().Animate(a.data(), a.size(), 0, 1, "tiny"); }}) {
    try {
      body(audio);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("tiny"), std::string::npos) << e.what();
    }
  }
  const std::string missing = (testing::Scratch() / "missing.wav").string();
  try {
    DefaultAnimator().AnimateFile(missing);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace voxface
