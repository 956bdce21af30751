// Rhubarb Lip Sync's mouth shapes and its cue timing (Rhubarb 1.14, DanielSWolf/rhubarb-lip-sync,
// rhubarb/src/animation/): a per-frame shape sequence becomes held mouth cues the way Rhubarb
// post-processes its rough animation — artistic timing (timingOptimization.cpp), pause shapes
// (pauseAnimation.cpp), in-betweens (tweening.cpp) and the --extendedShapes restriction
// (targetShapeSet.cpp). Rhubarb works on a 100 fps timeline, so cue times are whole centiseconds.
// Not reproduced: the phone-based rules (animationRules.cpp getShapeSets, roughAnimation.cpp) and
// the static-segment breaker (staticSegments.cpp), which need phones and their shape alternatives.
// docs/lipsync-formats.md describes every rule with its source.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace vox::controls {

// Rhubarb's order (core/Shape.h), which its tie-breaks depend on: A-F basic, G-H-X extended.
enum class MouthShape : std::uint8_t {
  A,  // closed lips: M, B, P
  B,  // clenched teeth: most consonants, EE
  C,  // open: EH, AE
  D,  // wide open: AA
  E,  // slightly rounded: AO, ER
  F,  // puckered: UW, OW, W
  G,  // upper teeth on lower lip: F, V
  H,  // tongue raised: long L
  X,  // idle, mouth at rest
};
inline constexpr int kMouthShapeCount = 9;

char MouthShapeLetter(MouthShape shape);

// A set of allowed shapes; Rhubarb's ShapeSet. Value type, cheap to copy.
class ShapeSet {
 public:
  constexpr ShapeSet() = default;
  static constexpr ShapeSet Basic() { return ShapeSet(0x3f); }  // A-F
  static constexpr ShapeSet All() { return ShapeSet(0x1ff); }
  constexpr bool Contains(MouthShape s) const { return (bits_ >> static_cast<int>(s)) & 1u; }
  constexpr void Insert(MouthShape s) { bits_ |= 1u << static_cast<int>(s); }
  constexpr bool operator==(const ShapeSet&) const = default;

 private:
  constexpr explicit ShapeSet(unsigned bits) : bits_(bits) {}
  unsigned bits_ = 0;
};

// The shapes `--extendedShapes VALUE` allows: always A-F, plus each letter of VALUE
// (case-insensitive, as Rhubarb's EnumConverter parses). Rhubarb's default is "GHX" (all nine).
// Throws vox::Error "Q is not a valid Shape value." for a letter that names no shape.
ShapeSet TargetShapeSet(std::string_view extended_shapes);

// The basic shape an extended one falls back to (animationRules.cpp getBasicShape): G→A, H→C,
// X→A; A-F map to themselves.
MouthShape BasicShape(MouthShape shape);
// `shape` if allowed, else its basic shape (targetShapeSet.cpp convertToTargetShapeSet).
MouthShape ToTargetShapeSet(MouthShape shape, const ShapeSet& target);

struct MouthCue {
  double start = 0;  // seconds
  double end = 0;    // seconds, exclusive; equals the next cue's start
  MouthShape shape = MouthShape::X;
  bool operator==(const MouthCue&) const = default;
};

// Each cue's shape through ToTargetShapeSet, then neighbours that became equal joined (Rhubarb's
// timelines always join equal neighbours).
std::vector<MouthCue> RestrictToShapeSet(const std::vector<MouthCue>& cues, const ShapeSet& target);

struct MouthCueOptions {
  // --extendedShapes; Rhubarb's default "GHX" allows all nine shapes.
  ShapeSet target = ShapeSet::All();
  // Artistic timing (timingOptimization.cpp): open/closed stretches of at least 8 cs, holds of
  // about 7 cs, short shapes dropped. Default on, as in Rhubarb.
  bool optimize_timing = true;
  // Shapes for X gaps between two shapes (pauseAnimation.cpp). Default on.
  bool animate_pauses = true;
  // In-betweens such as C between D and A (tweening.cpp). Default on.
  bool insert_tweens = true;
};

// Frame i of `frames` covers [i / fps, (i + 1) / fps); those times are floored to whole
// centiseconds, as Rhubarb's timeline holds them (so the last cue ends at n / fps truncated to
// 0.01 s, like Rhubarb's duration). Then, in Rhubarb's order (mouthAnimation.cpp animate): shapes
// outside `target` (X aside) fall back to their basic shape, timing, pauses, tweens, and the final
// restriction to `target` (X becomes A when X is not allowed). The cues are contiguous from 0.
// Throws vox::Error when fps is not a positive finite number.
std::vector<MouthCue> MakeMouthCues(const std::vector<MouthShape>& frames, double fps,
                                    const MouthCueOptions& options = {});

// The cues cut at `end` seconds (floored to a centisecond, as Rhubarb's duration): the motion's
// last frame may reach past the audio's end (its frames are ceil(duration * fps)).
std::vector<MouthCue> ClipCues(std::vector<MouthCue> cues, double end);

}  // namespace vox::controls
