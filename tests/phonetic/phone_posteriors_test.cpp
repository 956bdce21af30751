// The phonetic stream (src/phonetic/phone_posteriors.h): the class map, posteriors that are
// distributions, the decoder's known answers on synthetic speech (espeak-ng, skipped without it),
// the frame grid and long inputs cut into utterances.
#include "phonetic/phone_posteriors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "audio/audio_source.h"
#include "core/error.h"
#include "common/shell_util.h"

namespace vox::phonetic {
namespace {

int Class(const std::string& viseme) {
  const std::vector<std::string>& names = ColumnNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == "ph_" + viseme) return static_cast<int>(i);
  return -1;
}

// `text` spoken by espeak-ng at 16 kHz mono; empty when espeak-ng is not installed.
std::vector<float> Speak(const std::string& text, const std::string& file) {
  const auto wav = testutil::ScratchDir("voxface_phonetic") / file;
  if (testutil::Shell("espeak-ng -v en -s 140 -w '" + wav.string() + "' '" + text + "'").first != 0) return {};
  auto source = audio::OpenAudio(wav.string(), {});
  return audio::ReadAllSamples(*source);
}

void ExpectDistributions(const Eigen::MatrixXd& post) {
  ASSERT_TRUE(post.allFinite());
  EXPECT_GE(post.minCoeff(), 0.0);
  for (Eigen::Index t = 0; t < post.rows(); ++t) ASSERT_NEAR(post.row(t).sum(), 1.0, 1e-9) << "frame " << t;
}

TEST(PhoneClasses, MapTheCmuPhonesToVisemes) {
  ASSERT_EQ(ColumnNames().size(), 15u);
  EXPECT_EQ(ColumnNames().front(), "ph_sil");
  EXPECT_EQ(ClassOf("P"), Class("PP"));
  EXPECT_EQ(ClassOf("M"), Class("PP"));
  EXPECT_EQ(ClassOf("F"), Class("FF"));
  EXPECT_EQ(ClassOf("DH"), Class("TH"));
  EXPECT_EQ(ClassOf("SH"), Class("CH"));
  EXPECT_EQ(ClassOf("AA"), Class("aa"));
  EXPECT_EQ(ClassOf("IY"), Class("ih"));
  EXPECT_EQ(ClassOf("UW"), Class("ou"));
  EXPECT_EQ(ClassOf("OW"), Class("oh"));
  for (const char* filler : {"SIL", "<s>", "</s>", "<sil>", "[NOISE]"}) EXPECT_EQ(ClassOf(filler), 0) << filler;
  EXPECT_EQ(ClassOf("XX"), -1);
}

TEST(PhonePosteriors, SilenceIsSilence) {
  const std::vector<float> quiet(2 * kSampleRate, 0.0f);
  const Eigen::MatrixXd post = FramePosteriors(quiet, "silence");
  ASSERT_EQ(post.rows(), 200);
  ExpectDistributions(post);
  EXPECT_GT(post.col(0).mean(), 0.9);
  EXPECT_EQ(FramePosteriors({}, "empty").rows(), 0);
}

// Known answers: a speaker-independent recogniser hears an open vowel as open, a spread one as
// spread, a rounded one as rounded, and lips closing on "m" and "b".
TEST(PhonePosteriors, HearTheVowelsAndTheLips) {
  const std::vector<float> aa = Speak("father father father", "aa.wav");
  if (aa.empty()) GTEST_SKIP() << "espeak-ng not installed (scripts/install-deps)";
  const std::vector<float> ee = Speak("see me see me see me", "ee.wav");
  const std::vector<float> oo = Speak("who knew two shoes", "oo.wav");
  const std::vector<float> bb = Speak("mama bob mama bob", "bb.wav");
  auto mass = [](const std::vector<float>& x, const std::string& viseme) {
    const Eigen::MatrixXd p = FramePosteriors(x, "espeak");
    ExpectDistributions(p);
    return p.col(Class(viseme)).sum() / std::max(1e-9, p.rows() - p.col(0).sum());  // share of speech
  };
  EXPECT_GT(mass(aa, "aa"), mass(ee, "aa"));
  EXPECT_GT(mass(ee, "ih"), mass(aa, "ih"));
  EXPECT_GT(mass(oo, "ou"), mass(aa, "ou"));
  EXPECT_GT(mass(bb, "PP"), mass(ee, "PP"));
  EXPECT_GT(mass(bb, "PP"), 0.1);
}

TEST(Transcript, WordsAndTheirAlignmentGrammar) {
  EXPECT_EQ(TranscriptWords("Bin green, by S-zero; it's 2 AGAIN!\n"),
            (std::vector<std::string>{"bin", "green", "by", "s", "zero", "it's", "2", "again"}));
  EXPECT_TRUE(TranscriptWords(" \t\n.,").empty());
  std::vector<std::string> unknown;
  const std::string g = AlignmentGrammar({"bin", "xyzzyq", "zero"}, &unknown);
  EXPECT_EQ(unknown, std::vector<std::string>{"xyzzyq"});
  EXPECT_NE(g.find("#JSGF V1.0;"), std::string::npos) << g;
  // In order: bin's one pronunciation, free phones for the unknown word, zero's two.
  const std::size_t bin = g.find("( B IH N )"), any = g.find("<any>+"), zero = g.find("( Z IH R OW | Z IY R OW )");
  ASSERT_NE(bin, std::string::npos) << g;
  ASSERT_NE(zero, std::string::npos) << g;
  EXPECT_LT(bin, any);
  EXPECT_LT(any, zero);
}

// The transcript sharpens the stream where it is right: the lips' class gains on "mama bob",
// every frame stays a distribution, and a transcript the audio cannot follow falls back to the
// phone loop (the same posteriors as without one).
TEST(Transcript, AlignmentSharpensThePosteriors) {
  const std::vector<float> bb = Speak("mama bob mama bob", "bb.wav");
  if (bb.empty()) GTEST_SKIP() << "espeak-ng not installed (scripts/install-deps)";
  const Eigen::MatrixXd free = FramePosteriors(bb, "espeak");
  const Eigen::MatrixXd aligned = FramePosteriors(bb, "espeak", {"Mama, Bob. Mama, Bob."});
  ExpectDistributions(aligned);
  EXPECT_GT(aligned.col(Class("PP")).sum(), free.col(Class("PP")).sum());
  EXPECT_GT(aligned.col(Class("aa")).sum(), free.col(Class("aa")).sum());
  EXPECT_EQ(FramePosteriors(bb, "espeak", {" \n"}), free);  // no words: no constraint
}

// The model folder can be moved ($VOXFACE_POCKETSPHINX_MODELDIR); a missing one is an error that
// names it, the package and the way around it.
TEST(PhonePosteriors, AMissingAcousticModelIsAnErrorNamingIt) {
  ::setenv("VOXFACE_POCKETSPHINX_MODELDIR", "/nonexistent/pocketsphinx", 1);
  try {
    FramePosteriors(std::vector<float>(kSampleRate, 0.0f), "x.wav");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("x.wav"), std::string::npos) << what;
    EXPECT_NE(what.find("/nonexistent/pocketsphinx/en-us/en-us"), std::string::npos) << what;
    EXPECT_NE(what.find("pocketsphinx-en-us"), std::string::npos) << what;
    EXPECT_NE(what.find("--no-phonetic"), std::string::npos) << what;
  }
  ::unsetenv("VOXFACE_POCKETSPHINX_MODELDIR");
  EXPECT_EQ(FramePosteriors(std::vector<float>(kSampleRate, 0.0f), "x.wav").rows(), 100);
}

TEST(PhoneClassFeatures, OneFlooredLogRowPerVideoFrame) {
  const std::vector<float> quiet(kSampleRate, 0.0f);
  const Eigen::MatrixXd f = PhoneClassFeatures(quiet, Rational{25, 1}, 25, "silence");
  ASSERT_EQ(f.rows(), 25);
  ASSERT_EQ(f.cols(), 15);
  EXPECT_TRUE(f.allFinite());
  EXPECT_GE(f.minCoeff(), std::log(kPosteriorFloor) - 1e-12);
  EXPECT_LE(f.maxCoeff(), std::log(1.0 + kPosteriorFloor) + 1e-12);
  // Rows past the audio repeat its last frame rather than reading outside it.
  EXPECT_EQ(PhoneClassFeatures(quiet, Rational{25, 1}, 40, "silence").rows(), 40);
  EXPECT_EQ(PhoneClassFeatures({}, Rational{25, 1}, 3, "empty").rows(), 3);
}

// An input longer than one utterance is decoded in pieces cut at pauses: every frame is still a
// distribution, and the speech on either side of the cuts is still heard.
TEST(PhonePosteriors, LongInputsAreCutIntoUtterances) {
  std::vector<float> one = Speak("mama bob, mama bob. Father sees two shoes.", "long.wav");
  if (one.empty()) GTEST_SKIP() << "espeak-ng not installed (scripts/install-deps)";
  std::vector<float> x;
  while (x.size() < static_cast<std::size_t>(45 * kSampleRate)) x.insert(x.end(), one.begin(), one.end());
  const Eigen::MatrixXd post = FramePosteriors(x, "long");
  ASSERT_EQ(post.rows(), static_cast<Eigen::Index>(x.size() / 160));
  ExpectDistributions(post);
  // Each 15 s third holds speech (the cuts lose none of it).
  for (int third = 0; third < 3; ++third)
    EXPECT_LT(post.col(0).segment(third * 1500, 1500).mean(), 0.8) << "third " << third;
  // Deterministic, and the same on one core as on several: every utterance has a decoder of its
  // own, so none depends on which came before it.
  EXPECT_EQ(FramePosteriors(x, "long"), post);
  EXPECT_EQ(FramePosteriors(x, "long", {}, 1), post);
  EXPECT_EQ(FramePosteriors(x, "long", {}, 3), post);
}

}  // namespace
}  // namespace vox::phonetic
