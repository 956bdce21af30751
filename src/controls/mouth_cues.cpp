#include "controls/mouth_cues.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <optional>
#include <tuple>
#include <utility>

#include "core/error.h"

namespace vox::controls {
namespace {

using S = MouthShape;

// A continuous timeline of shapes in whole centiseconds over [start, end), with Rhubarb's
// JoiningContinuousTimeline semantics: Set() overwrites and clips to the range, and Runs() are
// maximal (equal neighbours joined). Rhubarb's own TimelineTests (testSetter) check Timeline::set
// against exactly this per-centisecond model, so one cell per centisecond is the faithful and
// simplest representation.
struct Run {
  int start, end;
  S shape;
  int Duration() const { return end - start; }
};

class Track {
 public:
  Track(int start, int end, S fill) : start_(start), cells_(std::max(0, end - start), fill) {}
  int start() const { return start_; }
  int end() const { return start_ + static_cast<int>(cells_.size()); }
  void Set(int from, int to, S shape) {
    for (int t = std::max(from, start()); t < std::min(to, end()); ++t) cells_[t - start_] = shape;
  }
  std::vector<Run> Runs() const {
    std::vector<Run> runs;
    for (int t = start(); t < end(); ++t) {
      const S s = cells_[t - start_];
      if (!runs.empty() && runs.back().shape == s) ++runs.back().end;
      else runs.push_back({t, t + 1, s});
    }
    return runs;
  }

 private:
  int start_;
  std::vector<S> cells_;
};

// The parts of `runs` (in time order) inside [from, to), clipped (Rhubarb's
// JoiningBoundedTimeline). A binary search, so retiming an hour of speech stays linear.
std::vector<Run> Clip(const std::vector<Run>& runs, int from, int to) {
  std::vector<Run> out;
  auto it =
      std::partition_point(runs.begin(), runs.end(), [&](const Run& r) { return r.end <= from; });
  for (; it != runs.end() && it->start < to; ++it)
    out.push_back({std::max(it->start, from), std::min(it->end, to), it->shape});
  return out;
}

// timingOptimization.cpp getRepresentativeShape: the shape with the most time in the window
// (ties to the earlier shape in A..X order, as std::max_element over Rhubarb's std::map does);
// C becomes D when any D is present, "D is more interesting".
S RepresentativeShape(const std::vector<Run>& window) {
  std::array<int, kMouthShapeCount> weight{};
  for (const Run& r : window) weight[static_cast<int>(r.shape)] += r.Duration();
  const int best =
      static_cast<int>(std::max_element(weight.begin(), weight.end()) - weight.begin());
  if (static_cast<S>(best) == S::C && weight[static_cast<int>(S::D)] > 0) return S::D;
  return static_cast<S>(best);
}

// timingOptimization.cpp getNextMinimalCandidateRange: the window of source shapes the next
// (right-to-left) hold summarises — 7 cs ("5 to 7 cs" avoids flicker without losing too much),
// or half the remainder when it holds more than one but fewer than two windows.
std::pair<int, int> CandidateWindow(const std::vector<Run>& src, int target_start, int target_end,
                                    int write) {
  constexpr int kMinShape = 7;
  const int remaining = write - target_start;
  const int length =
      remaining <= kMinShape || remaining >= 2 * kMinShape ? kMinShape : remaining / 2;
  int from = write - length, to = write;
  if (write == target_end) to = std::max(to, src.back().end);  // first step: all that follows
  if (from >= src.back().end) from = src.back().start;         // not yet at the source
  if (to <= src.front().start) to = src.front().end;           // past the source
  return {from, to};
}

// timingOptimization.cpp retime: redraws the shapes of `anim` within [src_start, src_end) into
// [target_start, target_end), right to left, one representative shape per window. Rhubarb also
// builds an "extended" window from the minimal one's first element; that element is already
// clipped to the window, so the extended window is the same range and its choice always equals
// the minimal one — only the minimal window is computed here.
std::vector<Run> Retime(const std::vector<Run>& anim, int src_start, int src_end, int target_start,
                        int target_end) {
  const std::vector<Run> src = Clip(anim, src_start, src_end);
  Track result(target_start, target_end, S::X);
  if (src.empty()) return result.Runs();
  for (int write = target_end; write > target_start;) {
    const auto [from, to] = CandidateWindow(src, target_start, target_end, write);
    const std::vector<Run> window = Clip(src, from, to);
    VOX_ASSERT(!window.empty());
    int start = window.front().start;
    // The left-most source shape is used up: it fills the rest of the target.
    if (start <= src.front().start) start = std::min(start, target_start);
    const int end = std::min(window.back().end, write);
    VOX_ASSERT(start < end);
    result.Set(start, end, RepresentativeShape(window));
    write = start;
  }
  return result.Runs();
}

enum class MouthState { kIdle, kClosed, kOpen };

// timingOptimization.cpp optimizeTiming: every stretch of open (B-H) or closed (A) shapes gets at
// least 8 cs "to visually register", starting at most 6 cs earlier, taken from the stretch before
// it (which keeps at least 1 cs); runs of short stretches share the time evenly. Within each
// stretch the shapes are retimed into holds.
Track OptimizeTiming(const Track& anim) {
  constexpr int kMinSegment = 8, kMaxExtension = 6;
  const std::vector<Run> runs = anim.Runs();
  struct Segment {
    int start, end;
    MouthState state;
  };
  std::vector<Segment> seg;
  for (const Run& r : runs) {
    const MouthState st = r.shape == S::X   ? MouthState::kIdle
                          : r.shape == S::A ? MouthState::kClosed
                                            : MouthState::kOpen;
    if (!seg.empty() && seg.back().state == st) seg.back().end = r.end;
    else seg.push_back({r.start, r.end, st});
  }
  const auto draw = [&](const Segment& s, int from, int to, Track& out) {
    for (const Run& r : Retime(runs, s.start, s.end, from, to)) out.Set(r.start, r.end, r.shape);
  };
  Track result(anim.start(), anim.end(), S::X);
  int result_start = anim.end();  // the earliest time already written (filled right to left)
  for (int i = static_cast<int>(seg.size()) - 1; i >= 0; --i) {
    if (seg[i].state == MouthState::kIdle) continue;
    result_start = std::min(seg[i].end, result_start);
    if (result_start - seg[i].start >= kMinSegment) {
      draw(seg[i], seg[i].start, result_start, result);
      result_start = seg[i].start;
      continue;
    }
    int j = i - 1;  // the stretch before the run of short ones
    while (j >= 0 && seg[j].state != MouthState::kIdle && seg[j].end - seg[j].start < kMinSegment)
      --j;
    const int count = i - j;
    const int wanted = kMinSegment * count - (seg[i].end - seg[j + 1].start);
    const int available = j >= 0 ? seg[j].end - seg[j].start - 1 : 0;
    const int targets_start = seg[j + 1].start - std::min({wanted, available, kMaxExtension});
    for (int k = i; k > j; --k) {
      const int length = (result_start - targets_start) / (k - j);
      draw(seg[k], result_start - length, result_start, result);
      result_start -= length;
    }
    i = j + 1;
  }
  return result;
}

// animationRules.cpp relax: the more relaxed shape a pause drifts to.
S Relax(S s) {
  static constexpr std::array<S, kMouthShapeCount> kRelaxed{S::A, S::B, S::B, S::C, S::C,
                                                            S::B, S::X, S::B, S::X};
  return kRelaxed[static_cast<int>(s)];
}

// pauseAnimation.cpp getPauseShape: under 12 cs hold the previous shape; up to 35 cs relax it,
// but never to the shape that follows ("looks odd"); longer pauses close the mouth.
S PauseShape(S previous, S next, int duration) {
  if (duration < 12) return previous;
  if (duration <= 35) {
    for (S current = previous;;) {
      const S relaxed = Relax(current);
      if (relaxed != next) return relaxed;
      if (relaxed == current) break;
      current = relaxed;
    }
  }
  return S::X;
}

Track AnimatePauses(const Track& anim) {
  Track result = anim;
  const std::vector<Run> r = anim.Runs();
  for (std::size_t i = 1; i + 1 < r.size(); ++i)
    if (r[i].shape == S::X)
      result.Set(r[i].start, r[i].end, PauseShape(r[i - 1].shape, r[i + 1].shape, r[i].Duration()));
  return result;
}

enum class TweenTiming { kEarly, kCentered, kLate };

// animationRules.cpp getTween: mostly one-way, because the mouth "pops" open without
// in-betweens and closes slowly.
std::optional<std::pair<S, TweenTiming>> Tween(S first, S second) {
  using T = TweenTiming;
  static constexpr std::tuple<S, S, S, T> kRules[] = {
      {S::D, S::A, S::C, T::kEarly},    {S::D, S::B, S::C, T::kCentered},
      {S::D, S::G, S::C, T::kEarly},    {S::D, S::X, S::C, T::kLate},
      {S::C, S::F, S::E, T::kCentered}, {S::F, S::C, S::E, T::kCentered},
      {S::D, S::F, S::E, T::kCentered}, {S::H, S::F, S::E, T::kLate},
      {S::F, S::H, S::E, T::kEarly}};
  for (const auto& [from, to, tween, timing] : kRules)
    if (from == first && to == second) return std::pair{tween, timing};
  return std::nullopt;
}

// tweening.cpp insertTweens: 4-8 cs in-betweens, taking a third of the shape they sit in (early:
// the end of the first, late: the start of the second) or a quarter of each when centred.
Track InsertTweens(const Track& anim) {
  constexpr int kMinTween = 4, kMaxTween = 8;
  Track result = anim;
  const std::vector<Run> r = anim.Runs();
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    const auto tween = Tween(r[i].shape, r[i + 1].shape);
    if (!tween) continue;
    const TweenTiming timing = tween->second;
    const int first = r[i].Duration(), second = r[i + 1].Duration();
    const int length = timing == TweenTiming::kEarly ? std::min(first / 3, kMaxTween)
                       : timing == TweenTiming::kLate
                           ? std::min(second / 3, kMaxTween)
                           : std::min({first / 4, second / 4, kMaxTween});
    const int start = timing == TweenTiming::kEarly  ? r[i].end - length
                      : timing == TweenTiming::kLate ? r[i + 1].start
                                                     : r[i].end - length / 2;
    if (length >= kMinTween) result.Set(start, start + length, tween->first);
  }
  return result;
}

}  // namespace

char MouthShapeLetter(MouthShape shape) { return "ABCDEFGHX"[static_cast<int>(shape)]; }

ShapeSet TargetShapeSet(std::string_view extended_shapes) {
  ShapeSet set = ShapeSet::Basic();
  for (const char c : extended_shapes) {
    const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    const auto at = std::string_view("ABCDEFGHX").find(upper);
    // Rhubarb's message quotes the letter; a control character (a NUL, a newline) is shown as
    // \xNN so that the error stays one printable line.
    if (at == std::string_view::npos) {
      if (std::isprint(static_cast<unsigned char>(c))) Fail("{} is not a valid Shape value.", c);
      Fail("\\x{:02x} is not a valid Shape value.", static_cast<unsigned char>(c));
    }
    set.Insert(static_cast<MouthShape>(at));
  }
  return set;
}

MouthShape BasicShape(MouthShape shape) {
  static constexpr std::array<S, kMouthShapeCount> kBasic{S::A, S::B, S::C, S::D, S::E,
                                                          S::F, S::A, S::C, S::A};
  return kBasic[static_cast<int>(shape)];
}

MouthShape ToTargetShapeSet(MouthShape shape, const ShapeSet& target) {
  if (target.Contains(shape)) return shape;
  const MouthShape basic = BasicShape(shape);
  // Rhubarb throws the same; a set from TargetShapeSet always holds A-F.
  if (!target.Contains(basic))
    Fail("Target shape set must contain basic shape {}.", MouthShapeLetter(basic));
  return basic;
}

std::vector<MouthCue> RestrictToShapeSet(const std::vector<MouthCue>& cues,
                                         const ShapeSet& target) {
  std::vector<MouthCue> out;
  for (MouthCue cue : cues) {
    cue.shape = ToTargetShapeSet(cue.shape, target);
    if (!out.empty() && out.back().shape == cue.shape && out.back().end == cue.start)
      out.back().end = cue.end;
    else out.push_back(cue);
  }
  return out;
}

std::vector<MouthCue> MakeMouthCues(const std::vector<MouthShape>& frames, double fps,
                                    const MouthCueOptions& options) {
  if (!(fps > 0) || !std::isfinite(fps))
    Fail("mouth cues: frame rate {} is not a positive number", fps);
  // The small epsilon keeps exact products (e.g. 3 frames at 30 fps = 10 cs) from flooring down.
  const auto cs = [fps](std::size_t i) {
    return static_cast<int>(std::floor(static_cast<double>(i) * 100.0 / fps + 1e-9));
  };
  // Rhubarb restricts its shape rules to the target set plus X before animating (X is needed for
  // pauses and replaced at the end), so no stage sees a shape the user excluded.
  ShapeSet with_x = options.target;
  with_x.Insert(S::X);
  Track anim(0, cs(frames.size()), S::X);
  for (std::size_t i = 0; i < frames.size(); ++i)
    anim.Set(cs(i), cs(i + 1), ToTargetShapeSet(frames[i], with_x));
  if (options.optimize_timing) anim = OptimizeTiming(anim);
  if (options.animate_pauses) anim = AnimatePauses(anim);
  if (options.insert_tweens) anim = InsertTweens(anim);
  std::vector<MouthCue> cues;
  for (const Run& r : anim.Runs()) cues.push_back({r.start / 100.0, r.end / 100.0, r.shape});
  return RestrictToShapeSet(cues, options.target);
}

std::vector<MouthCue> ClipCues(std::vector<MouthCue> cues, double end) {
  const double cut = std::floor(end * 100 + 1e-6) / 100;
  while (!cues.empty() && cues.back().start >= cut - 1e-9) cues.pop_back();
  if (!cues.empty() && cues.back().end > cut) cues.back().end = cut;
  return cues;
}

}  // namespace vox::controls
