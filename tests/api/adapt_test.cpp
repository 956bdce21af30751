// Model::AdaptedTo (`voxface adapt`): the warp from a known pitch, stored and read back, applied
// by every Animator of the adapted model as --warp would, and the errors.
#include <gtest/gtest.h>

#include "api/api_test_util.h"

namespace voxface {
namespace {

using testing::ErrorOf;

TEST(ApiAdapt, WarpAndTransformAreStoredAndApplied) {
  const Model base = Model::Default();
  EXPECT_DOUBLE_EQ(base.warp(), 1.0);
  // A 220 Hz voice, twice the default model's speaker's pitch (~106 Hz): cbrt(0.48) = 0.78, so
  // the lowest warp the range allows.
  const auto wav = testing::Scratch() / "adapt_tone_44k_stereo.wav";
  testing::WriteFloatWav(wav, testing::Tone(44100, 2, 4.0), 44100, 2);  // any rate and channels
  const Model adapted = base.AdaptedTo({wav.string()});
  EXPECT_NEAR(adapted.warp(), 0.84, 1e-9);
  // Deterministic, and the warp survives the file.
  EXPECT_EQ(adapted.ToBytes(), base.AdaptedTo({wav.string()}).ToBytes());
  const std::string bytes = adapted.ToBytes();
  const Model back = Model::FromBytes(bytes.data(), bytes.size(), "adapted");
  EXPECT_NEAR(back.warp(), 0.84, 1e-9);
  EXPECT_NE(back.provenance_json().find("\"adaptation\""), std::string::npos);
  EXPECT_NE(back.provenance_json().find("\"median_f0_hz\""), std::string::npos);
  EXPECT_NE(back.provenance_json().find("\"vtln-pitch+fmllr\""), std::string::npos);
  // The adapted model animates as the base model with that warp and the feature transform
  // estimated under it (Fmllr.AdaptStoresTheTransformAndAnimateAppliesIt checks the features):
  // not as the warp alone. Its face is the base's.
  const std::vector<float> mono = testing::Tone(16000, 1, 1.5);
  AnimateOptions warped;
  warped.warp = 0.84;
  const Motion a = Animator(back).Animate(mono.data(), mono.size(), 16000);
  const Motion b = Animator(base, warped).Animate(mono.data(), mono.size(), 16000);
  EXPECT_EQ(a.frames(), b.frames());
  EXPECT_GT(testing::MaxPointDiff(a, b), 0.0);
  EXPECT_EQ(testing::MaxPointDiff(a, Animator(back).Animate(mono.data(), mono.size(), 16000)), 0.0);
  EXPECT_EQ(back.point_names(), base.point_names());
  EXPECT_EQ(back.states(), base.states());
}

TEST(ApiAdapt, TooLittleVoiceIsAnErrorGivingTheMinimum) {
  const auto short_wav = testing::Scratch() / "adapt_short.wav";
  testing::WriteFloatWav(short_wav, testing::Tone(16000, 1, 1.0), 16000, 1);
  const std::string e = ErrorOf([&] { Model::Default().AdaptedTo({short_wav.string()}); });
  EXPECT_NE(e.find("at least 2 s voiced"), std::string::npos) << e;
  const auto silence = testing::Scratch() / "adapt_silence.wav";
  testing::WriteFloatWav(silence, std::vector<float>(16000 * 5, 0.0f), 16000, 1);
  EXPECT_NE(ErrorOf([&] { Model::Default().AdaptedTo({silence.string()}); }).find("0.0 s of voiced speech"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { Model::Default().AdaptedTo({"/no/such.wav"}); }).find("/no/such.wav"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { Model::Default().AdaptedTo({}); }).find("no audio"), std::string::npos);
}

}  // namespace
}  // namespace voxface
