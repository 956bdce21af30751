// Rhubarb 1.14's cue rules (rhubarb/src/animation/), each case worked out by hand from the rule
// it names. Rhubarb has no tests of its animation stages (rhubarb/tests/ covers timelines, G2P,
// WAVE reading, strings); its TimelineTests autoJoin case is re-expressed in JoinsEqualFrames.
// At 100 fps one frame is one centisecond, Rhubarb's time unit, so "D:20" is 0.20 s of D.
#include "controls/mouth_cues.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <utility>

#include "core/error.h"

namespace vox::controls {
namespace {

// "X:10 B:2" -> ten X frames, two B frames.
std::vector<MouthShape> Frames(const std::string& spec) {
  std::vector<MouthShape> frames;
  std::istringstream in(spec);
  std::string item;
  while (in >> item) {
    const auto shape = static_cast<MouthShape>(std::string("ABCDEFGHX").find(item[0]));
    frames.insert(frames.end(), std::stoul(item.substr(2)), shape);
  }
  return frames;
}

// Cues as "X 0-50 B 50-53" in centiseconds.
std::string Show(const std::vector<MouthCue>& cues) {
  std::string s;
  for (const MouthCue& c : cues) {
    if (!s.empty()) s += ' ';
    s += std::string(1, MouthShapeLetter(c.shape)) + ' ' +
         std::to_string(std::lround(c.start * 100)) + '-' +
         std::to_string(std::lround(c.end * 100));
  }
  return s;
}

MouthCueOptions Only(bool timing, bool pauses, bool tweens, std::string_view extended = "GHX") {
  return {TargetShapeSet(extended), timing, pauses, tweens};
}

std::string Cues(const std::string& spec, const MouthCueOptions& o) {
  return Show(MakeMouthCues(Frames(spec), 100, o));
}

TEST(MouthCues, JoinsEqualFrames) {
  EXPECT_EQ(Cues("X:5 X:5 B:3", Only(false, false, false)), "X 0-10 B 10-13");
  EXPECT_EQ(Cues("", {}), "");
}

TEST(MouthCues, FramesBecomeWholeCentiseconds) {
  using S = MouthShape;
  // 25 fps: 4 cs per frame. 30 fps: boundaries 0, 3.3, 6.7, 10 cs floored to 0, 3, 6, 10.
  EXPECT_EQ(Show(MakeMouthCues({S::X, S::B, S::B, S::X}, 25, Only(false, false, false))),
            "X 0-4 B 4-12 X 12-16");
  EXPECT_EQ(Show(MakeMouthCues({S::X, S::B, S::X}, 30, Only(false, false, false))),
            "X 0-3 B 3-6 X 6-10");
  EXPECT_THROW(MakeMouthCues({S::X}, 0, {}), Error);
  EXPECT_THROW(MakeMouthCues({S::X}, -25, {}), Error);
}

TEST(MouthCues, ShapeSets) {
  // main.cpp getTargetShapeSet: A-F always, plus the letters of --extendedShapes, any case.
  EXPECT_EQ(TargetShapeSet("GHX"), ShapeSet::All());
  EXPECT_EQ(TargetShapeSet("ghx"), ShapeSet::All());
  EXPECT_EQ(TargetShapeSet(""), ShapeSet::Basic());
  EXPECT_TRUE(TargetShapeSet("X").Contains(MouthShape::X));
  EXPECT_FALSE(TargetShapeSet("X").Contains(MouthShape::G));
  try {
    TargetShapeSet("GQ");
    ADD_FAILURE() << "no throw";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "Q is not a valid Shape value.");
  }
  // fuzz_cli_values: a control character went into the message as is (a NUL emptied it, a
  // newline would split it); it is shown escaped.
  for (const auto& [text, message] : {std::pair<std::string, std::string>{std::string("G\0", 2), "\\x00 is not a valid Shape value."},
                                      {"\n", "\\x0a is not a valid Shape value."}}) {
    try {
      TargetShapeSet(text);
      ADD_FAILURE() << "no throw";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  }
  // animationRules.cpp getBasicShape: G->A, H->C, X->A.
  EXPECT_EQ(BasicShape(MouthShape::G), MouthShape::A);
  EXPECT_EQ(BasicShape(MouthShape::H), MouthShape::C);
  EXPECT_EQ(BasicShape(MouthShape::X), MouthShape::A);
  EXPECT_EQ(BasicShape(MouthShape::E), MouthShape::E);
  EXPECT_EQ(ToTargetShapeSet(MouthShape::G, TargetShapeSet("X")), MouthShape::A);
  EXPECT_EQ(ToTargetShapeSet(MouthShape::X, TargetShapeSet("X")), MouthShape::X);
  EXPECT_EQ(Show(RestrictToShapeSet(
                {{0, 0.1, MouthShape::X}, {0.1, 0.2, MouthShape::A}, {0.2, 0.3, MouthShape::H}},
                ShapeSet::Basic())),
            "A 0-20 C 20-30");
}

TEST(MouthCues, ExcludedShapesFallBackBeforeAndXAfterAnimating) {
  // G and H fall back at once; X survives the stages (pauses need it) and becomes A at the end.
  EXPECT_EQ(Cues("G:10 H:10 X:10", Only(false, false, false, "")), "A 0-10 C 10-20 A 20-30");
  EXPECT_EQ(Cues("G:10 H:10 X:10", Only(false, false, false, "X")), "A 0-10 C 10-20 X 20-30");
}

TEST(MouthCues, Tweens) {
  const MouthCueOptions o = Only(false, false, true);
  // D->A early C: a third of D (6 cs, within 4-8) at its end.
  EXPECT_EQ(Cues("D:20 A:20", o), "D 0-14 C 14-20 A 20-40");
  // The mouth pops open: no tween from A to D.
  EXPECT_EQ(Cues("A:20 D:20", o), "A 0-20 D 20-40");
  // D->B centred C: a quarter of the shorter (5 cs), starting 2 cs (5 / 2) before the change.
  EXPECT_EQ(Cues("D:20 B:20", o), "D 0-18 C 18-23 B 23-40");
  // D->X late C: a third of X (4 cs) at its start.
  EXPECT_EQ(Cues("D:30 X:12", o), "D 0-30 C 30-34 X 34-42");
  // Under 4 cs no tween: 11 / 3 = 3.
  EXPECT_EQ(Cues("D:11 A:20", o), "D 0-11 A 11-31");
  // Capped at 8 cs: H->F late E, F->H early E, D->F centred E.
  EXPECT_EQ(Cues("H:30 F:30", o), "H 0-30 E 30-38 F 38-60");
  EXPECT_EQ(Cues("F:30 H:30", o), "F 0-22 E 22-30 H 30-60");
  EXPECT_EQ(Cues("D:60 F:60", o), "D 0-56 E 56-64 F 64-120");
}

TEST(MouthCues, Pauses) {
  const MouthCueOptions o = Only(false, true, false);
  // Under 12 cs: hold the previous shape.
  EXPECT_EQ(Cues("B:20 X:11 C:20", o), "B 0-31 C 31-51");
  // 12-35 cs: relax the previous shape (D->C), unless that is the next shape (then C->B).
  EXPECT_EQ(Cues("D:20 X:20 B:20", o), "D 0-20 C 20-40 B 40-60");
  EXPECT_EQ(Cues("D:20 X:35 C:20", o), "D 0-20 B 20-55 C 55-75");
  // B relaxes to itself, the next shape: going in circles, so close the mouth.
  EXPECT_EQ(Cues("B:20 X:20 B:20", o), "B 0-20 X 20-40 B 40-60");
  // Over 35 cs: close the mouth. G relaxes to X.
  EXPECT_EQ(Cues("B:20 X:36 C:20", o), "B 0-20 X 20-56 C 56-76");
  EXPECT_EQ(Cues("G:20 X:20 B:20", o), "G 0-20 X 20-40 B 40-60");
  // Leading and trailing silence has no shape on both sides and stays X.
  EXPECT_EQ(Cues("X:20 B:20 X:20", o), "X 0-20 B 20-40 X 40-60");
}

TEST(MouthCues, TimingLengthensShortStretches) {
  const MouthCueOptions o = Only(true, false, false);
  // A 3 cs open stretch grows to 8 cs, taking 5 cs (at most 6) from the silence before it.
  EXPECT_EQ(Cues("X:50 B:3 X:47", o), "X 0-45 B 45-53 X 53-100");
  // Two short stretches (closed 3, open 4) share 7 + 6 cs evenly from the right: 6 each, then 7.
  EXPECT_EQ(Cues("X:50 A:3 B:4 X:43", o), "X 0-44 A 44-51 B 51-57 X 57-100");
  // At the very start nothing can be borrowed. Rhubarb's retiming then leaves 1 cs of X between
  // the two stretches (the closed stretch's window ends where its 3 cs of source end).
  EXPECT_EQ(Cues("A:3 B:4 X:93", o), "A 0-3 X 3-4 B 4-7 X 7-100");
  // Long stretches keep their place.
  EXPECT_EQ(Cues("X:50 D:30 A:20 X:50", o), "X 0-50 D 50-80 A 80-100 X 100-150");
}

TEST(MouthCues, TimingMergesJitterIntoHolds) {
  const MouthCueOptions o = Only(true, false, false);
  // Windows of 7, 6 (13 / 2) and 7 cs from the right; the 2 cs of B lose to C in the last one.
  EXPECT_EQ(Cues("X:10 B:2 C:18 X:20", o), "X 0-10 C 10-30 X 30-50");
  // C wins the last window (5 cs against 2) but any D makes it D, "more interesting".
  EXPECT_EQ(Cues("X:10 C:5 D:2 C:13 X:20", o), "X 0-10 D 10-17 C 17-30 X 30-50");
}

TEST(MouthCues, AllStagesInRhubarbsOrder) {
  // Timing keeps both stretches, then D->A gets its early C (8 cs, a third of 30 capped).
  EXPECT_EQ(Cues("X:50 D:30 A:20 X:50", {}), "X 0-50 D 50-72 C 72-80 A 80-100 X 100-150");
  // Without X in the set, the silences become A at the very end and join the closed mouth.
  EXPECT_EQ(Cues("X:50 D:30 A:20 X:50", Only(true, true, true, "")),
            "A 0-50 D 50-72 C 72-80 A 80-150");
}

TEST(MouthCues, JitteryInputGivesFewerContiguousCuesInTheTargetSet) {
  // 10 s of random shapes held 1-3 cs: far more changes than an animator would draw.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> shape(0, kMouthShapeCount - 1), hold(1, 3);
  std::vector<MouthShape> frames;
  while (frames.size() < 1000)
    frames.insert(frames.end(), hold(rng), static_cast<MouthShape>(shape(rng)));
  frames.resize(1000);
  std::size_t runs = 1;
  for (std::size_t i = 1; i < frames.size(); ++i) runs += frames[i] != frames[i - 1];
  for (const std::string_view extended : {"GHX", "X", ""}) {
    const ShapeSet target = TargetShapeSet(extended);
    const std::vector<MouthCue> cues = MakeMouthCues(frames, 100, {target});
    ASSERT_FALSE(cues.empty());
    EXPECT_EQ(cues.front().start, 0.0);
    EXPECT_EQ(cues.back().end, 10.0);
    for (std::size_t i = 0; i < cues.size(); ++i) {
      EXPECT_GT(cues[i].end, cues[i].start);
      EXPECT_TRUE(target.Contains(cues[i].shape)) << extended;
      if (i > 0) {
        EXPECT_EQ(cues[i].start, cues[i - 1].end);
        EXPECT_NE(cues[i].shape, cues[i - 1].shape);
      }
    }
    // The 7 cs holds of the timing stage keep fewer than half of the changes.
    EXPECT_LT(cues.size(), runs / 2) << extended;
  }
}

}  // namespace
}  // namespace vox::controls
