// GRID s1 checks (Shared): automatic initialisation on every clip, stable tracking, registered
// eye corners still, lip opening following the speech energy. Tracks a sample of clips by
// default; VOX_TRACK_GRID_ALL=1 (scripts/track-grid) runs all 100 and prints the figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>


#include "audio/audio_source.h"
#include "core/error.h"
#include "track/frame_source.h"
#include "track/mesh/mesh_backend.h"
#include "track/mesh/mesh_tracker.h"
#include "support/synthetic_face.h"
#include "track/track_test_util.h"
#include "track/track_video.h"
#include "track/tracker.h"

namespace vox::track {
namespace {

namespace fs = std::filesystem;

double Correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t n = std::min(a.size(), b.size());
  double ma = 0, mb = 0;
  for (size_t i = 0; i < n; ++i) ma += a[i] / n, mb += b[i] / n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

// 1 inside a spoken word, 0 in `sil`/`sp` (align units: 1/25000 s, 1000 per frame).
std::vector<double> SpeechIndicator(const std::string& clip, int frames) {
  const fs::path align = fs::path(clip).parent_path().parent_path() / "align" /
                         (fs::path(clip).stem().string() + ".align");
  std::vector<double> s(frames, 0.0);
  std::ifstream in(align);
  double a = 0, b = 0;
  std::string word;
  while (in >> a >> b >> word)
    if (word != "sil" && word != "sp")
      for (int t = 0; t < frames; ++t)
        if (t * 1000.0 >= a && t * 1000.0 < b) s[t] = 1;
  return s;
}

// RMS of the audio over each video frame's 40 ms.
std::vector<double> RmsPerFrame(const std::string& clip, int frames, double fps) {
  auto src = audio::OpenAudio(clip, {});
  std::vector<float> all, buf(4096);
  while (size_t n = src->Read(buf.data(), buf.size())) all.insert(all.end(), buf.begin(), buf.begin() + n);
  std::vector<double> rms(frames, 0.0);
  const double per = src->sample_rate() / fps;
  for (int t = 0; t < frames; ++t) {
    const size_t a = static_cast<size_t>(t * per), b = std::min(all.size(), static_cast<size_t>((t + 1) * per));
    double e = 0;
    for (size_t i = a; i < b; ++i) e += all[i] * all[i];
    rms[t] = b > a ? std::sqrt(e / (b - a)) : 0.0;
  }
  return rms;
}

struct ClipFigures {
  double eye_jitter_median = 0;  // registered eye corners, px per frame
  double lip_r_speech = 0, lip_r_rms = 0;
  // The inner-lip opening's spread over the clip (95th minus 5th percentile), in inter-ocular
  // distances: a correlation is blind to a tracker that reads a tenth of the real opening.
  double lip_range_iod = 0;
  double min_conf = 1, low_conf_fraction = 0;
  // Largest registered displacement of any point between the first tracked frame and the last,
  // over the inter-ocular distance. GRID sentences start and end in silence with the mouth at
  // rest, so a point that stayed on its feature returns to where it began; a lost point (one
  // that slid off onto the cheek or background) does not.
  double return_error_iod = 0;
  std::string worst_point;
  // The same over the upper face only (brows, eyes, nose): the points that a speaker's mouth and
  // jaw pose at the clip's ends cannot move (GRID speakers often open the mouth before speaking).
  double upper_return_error_iod = 0;
  int first_tracked = -1;  // first frame with any confidence
};

int Find(const Tracks& tr, const std::string& name) {
  for (int k = 0; k < tr.points(); ++k)
    if (tr.names[k] == name) return k;
  ADD_FAILURE() << "no point " << name;
  return 0;
}

// The mouth opening of a track: the inner lip mid-points where the set has them (the 68 points),
// the lip mid-points otherwise (the mesh's template).
std::pair<int, int> Lips(const Tracks& tr) {
  const bool inner = std::find(tr.names.begin(), tr.names.end(), "lip_inner_upper_mid") != tr.names.end();
  return inner ? std::pair{Find(tr, "lip_inner_upper_mid"), Find(tr, "lip_inner_lower_mid")}
               : std::pair{Find(tr, "lip_upper_mid"), Find(tr, "lip_lower_mid")};
}

ClipFigures Evaluate(const std::string& clip, const Tracks& tr) {
  ClipFigures f;
  std::vector<double> jitter;
  for (const char* n : {"eye_l_outer", "eye_l_inner", "eye_r_inner", "eye_r_outer"}) {
    const int k = Find(tr, n);
    for (int t = 1; t < tr.frames(); ++t)
      jitter.push_back(std::hypot(tr.rx(t, k) - tr.rx(t - 1, k), tr.ry(t, k) - tr.ry(t - 1, k)));
  }
  std::nth_element(jitter.begin(), jitter.begin() + jitter.size() / 2, jitter.end());
  f.eye_jitter_median = jitter[jitter.size() / 2];
  const auto [up, lo] = Lips(tr);
  std::vector<double> open;
  for (int t = 0; t < tr.frames(); ++t) open.push_back(tr.ry(t, lo) - tr.ry(t, up));
  f.lip_r_speech = Correlation(open, SpeechIndicator(clip, tr.frames()));
  f.lip_r_rms = Correlation(open, RmsPerFrame(clip, tr.frames(), tr.fps));
  {
    std::vector<double> sorted = open;
    std::sort(sorted.begin(), sorted.end());
    const int el = Find(tr, "eye_l_outer"), er = Find(tr, "eye_r_outer");
    const double iod = std::hypot(tr.rx(0, er) - tr.rx(0, el), tr.ry(0, er) - tr.ry(0, el));
    const auto at = [&](double p) { return sorted[static_cast<std::size_t>(p * (sorted.size() - 1))]; };
    f.lip_range_iod = iod > 0 ? (at(0.95) - at(0.05)) / iod : 0;
  }
  // Frames before the start (no face yet: every confidence 0) are not counted.
  int started = 0, low = 0, first = -1;
  f.min_conf = 1;
  for (int t = 0; t < tr.frames(); ++t) {
    if (tr.conf.row(t).maxCoeff() == 0) continue;
    if (first < 0) first = t;
    ++started;
    f.min_conf = std::min(f.min_conf, tr.conf.row(t).minCoeff());
    low += static_cast<int>((tr.conf.row(t).array() < 0.05).count());
  }
  f.first_tracked = first;
  if (first < 0) return f;
  f.low_conf_fraction = started ? static_cast<double>(low) / (started * tr.points()) : 1.0;
  const int el = Find(tr, "eye_l_outer"), er = Find(tr, "eye_r_outer");
  const double iod = std::hypot(tr.rx(first, er) - tr.rx(first, el), tr.ry(first, er) - tr.ry(first, el));
  const int last = tr.frames() - 1;
  for (int k = 0; k < tr.points(); ++k) {
    const double d = std::hypot(tr.rx(last, k) - tr.rx(first, k), tr.ry(last, k) - tr.ry(first, k)) / iod;
    if (d > f.return_error_iod) f.return_error_iod = d, f.worst_point = tr.names[k];
    const std::string& n = tr.names[k];
    const bool upper = n.rfind("brow", 0) == 0 || n.rfind("eye", 0) == 0 || n.rfind("nose", 0) == 0 ||
                       n.rfind("nostril", 0) == 0;
    if (upper) f.upper_return_error_iod = std::max(f.upper_return_error_iod, d);
  }
  return f;
}

struct GridSummary {
  double jitter = 0, r_speech = 0, r_rms = 0, r_min = 1, return_mean = 0, return_max = 0, low_conf = 0;
  double lip_range_iod = 0;  // mean over the clips
  int negative = 0, clips = 0;
};

// Tracks `clips` with one tracker and prints each clip's figures and the summary line that
// docs/tracking.md quotes.
GridSummary TrackGrid(const std::vector<std::string>& clips, const TrackVideoOptions& options,
                      bool whole_face_returns) {
  const std::unique_ptr<Tracker> tracker = MakeTracker(options);
  GridSummary g;
  std::vector<double> jit, rs, rr, ret, lip_ranges;
  for (const std::string& c : clips) {
    const ClipFigures f = Evaluate(c, tracker->Track(c));
    std::printf("%s %s: eye jitter median %.3f px, lip r (speech) %.2f, r (rms) %.2f, min conf %.2f, "
                "conf<0.05 %.3f, return error %.3f IOD (%s)\n",
                options.tracker.c_str(), fs::path(c).stem().c_str(), f.eye_jitter_median, f.lip_r_speech,
                f.lip_r_rms, f.min_conf, f.low_conf_fraction, f.return_error_iod, f.worst_point.c_str());
    EXPECT_GE(f.first_tracked, 0) << c << ": never initialised";
    EXPECT_LE(f.first_tracked, 12) << c << ": initialised late";
    jit.push_back(f.eye_jitter_median);
    rs.push_back(f.lip_r_speech);
    lip_ranges.push_back(f.lip_range_iod);
    rr.push_back(f.lip_r_rms);
    ret.push_back(f.return_error_iod);
    g.low_conf = std::max(g.low_conf, f.low_conf_fraction);
    g.negative += f.lip_r_speech < 0;
    g.r_min = std::min(g.r_min, f.lip_r_speech);
    // A tenth of the eye span (~6 px here): well beyond the rest-pose differences of a closed
    // mouth, well below the distance to the next feature a lost point would have slid to. The
    // mesh's points can slide off their features, so all of them are held to it; the landmark
    // fits keep a face's shape, and their jaw and lips at the clip's ends are where the speaker
    // put them (some open the mouth before speaking), so only the upper face is.
    if (whole_face_returns) {
      EXPECT_LT(f.return_error_iod, 0.1) << c << ": " << f.worst_point << " did not return (lost)";
    }
    EXPECT_LT(f.upper_return_error_iod, 0.1) << c << ": an upper-face point did not return (lost)";
  }
  auto mean = [](const std::vector<double>& v) { double s = 0; for (double x : v) s += x; return s / v.size(); };
  auto median = [](std::vector<double> v) { std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end()); return v[v.size() / 2]; };
  g.clips = static_cast<int>(clips.size());
  g.jitter = median(jit);
  g.r_speech = mean(rs);
  g.lip_range_iod = mean(lip_ranges);
  std::printf("%s: lip opening range (p95 - p5) mean %.3f IOD over %zu clips\n", options.tracker.c_str(),
              g.lip_range_iod, lip_ranges.size());
  g.r_rms = mean(rr);
  g.return_mean = mean(ret);
  g.return_max = *std::max_element(ret.begin(), ret.end());
  std::printf("GRID %s over %d clips: eye jitter median of clips %.3f px (mean %.3f), lip r speech mean %.3f "
              "(min %.3f, %d negative), lip r rms %.3f, return error mean %.3f max %.3f IOD, worst conf<0.05 "
              "fraction %.3f\n",
              options.tracker.c_str(), g.clips, g.jitter, mean(jit), g.r_speech, g.r_min, g.negative, g.r_rms,
              g.return_mean, g.return_max, g.low_conf);
  return g;
}

TEST(TrackGridShared, InitialisesAutomaticallyOnEveryClip) {
  const auto clips = testing::GridClips();
  if (clips.empty()) GTEST_SKIP() << "../shared not present";
  int ok = 0;
  for (const std::string& c : clips) {
    try {
      const auto pts = InitialPoints(c, testing::DefaultOptions()).points;
      const FaceTemplate& face = DefaultFaceTemplate();
      const double eyes = cv::norm(pts[face.Find("eye_r_outer")] - pts[face.Find("eye_l_outer")]);
      EXPECT_GT(eyes, 40) << c;
      EXPECT_LT(eyes, 200) << c;
      // The mouth below the nose and the chin below the mouth, in proportion: on GRID s1 the
      // nose tip to upper lip is 0.35-0.5 eye spans and lower lip to chin 0.25-0.45. A mouth
      // refined onto the nostrils (0.1) or a chin on the collar (0.8) fails here.
      const double nose_lip = (pts[face.Find("lip_upper_mid")].y - pts[face.Find("nose_tip")].y) / eyes;
      const double lip_chin = (pts[face.Find("chin")].y - pts[face.Find("lip_lower_mid")].y) / eyes;
      EXPECT_GT(nose_lip, 0.25) << c << ": mouth too close to the nose";
      EXPECT_LT(nose_lip, 0.6) << c;
      EXPECT_GT(lip_chin, 0.2) << c << ": chin too close to the mouth";
      EXPECT_LT(lip_chin, 0.55) << c << ": chin too low";
      ++ok;
    } catch (const Error& e) {
      ADD_FAILURE() << DescribeException(e);
    }
  }
  std::printf("GRID: initialised automatically on %d of %zu clips\n", ok, clips.size());
  EXPECT_EQ(ok, static_cast<int>(clips.size()));
}

// The mesh: a sample of clips (all 100 with VOX_TRACK_GRID_ALL=1, scripts/track-grid).
TEST(TrackGridShared, MeshTracksStablyAndLipsFollowSpeech) {
  auto clips = testing::GridClips();
  if (clips.empty()) GTEST_SKIP() << "../shared not present";
  if (std::getenv("VOX_TRACK_GRID_ALL") == nullptr) clips = {clips[0], clips[clips.size() / 2]};
  TrackVideoOptions o;
  o.tracker = "mesh";
  const GridSummary g = TrackGrid(clips, o, true);
  EXPECT_LT(g.jitter, 0.5);
  EXPECT_GT(g.r_speech, 0.3);
  EXPECT_GT(g.r_rms, 0.3);
  // Measured (session 6): 0.038 IOD on these 2 clips (its 26-point lip pair); a tenfold
  // under-read, as the grey mesh once had, would give ~0.004.
  EXPECT_GT(g.lip_range_iod, 0.02) << "the mesh reads too little of the lips' opening";
}

// The default dlib backend on all 100 clips: every clip initialised, no point lost, registered
// eye corners still, and the inner-lip opening following speech in every clip.
TEST(TrackGridShared, DlibTracksEveryClipAndLipsFollowSpeech) {
  const auto clips = testing::GridClips();
  if (clips.empty()) GTEST_SKIP() << "../shared not present";
  TrackVideoOptions o;
  o.tracker = "dlib";
  const GridSummary g = TrackGrid(clips, o, false);
  EXPECT_LE(g.jitter, 0.05);
  EXPECT_EQ(g.negative, 0);
  EXPECT_GE(g.r_speech, 0.70);
  // Measured (session 6): 0.098 IOD mean over the 100 clips (about 6 px of inner-lip gap).
  EXPECT_GT(g.lip_range_iod, 0.05) << "dlib reads too little of the lips' opening";
}

// Known motion with a real face: frame 0 of a GRID clip, warped by translation, ±5° rotation,
// ±6 % scale and a mouth opening, plus noise (the issue's bounds: mean <= 0.5 px, max <= 2 px).
TEST(KnownMotionShared, GridFaceTrackedWithinIssueBounds) {
  const std::string clip = testing::GridClip("bbaf2n");
  if (clip.empty()) GTEST_SKIP() << "../shared not present";
  VideoFileSource src(clip);
  cv::Mat gray, bgr;
  double t = 0;
  ASSERT_TRUE(src.Next(&gray, &bgr, &t));
  const auto pts = InitialPoints(clip, testing::DefaultOptions()).points;
  // In colour, as the video gives it: the lip points track the lip channel.
  const KnownMotion km = MakeKnownMotion(bgr, pts, DefaultFaceTemplate(), 100, 3.0, 13);
  MemoryFrameSource mem(km.bgr, 25);
  const Tracks tr = MeshTracker(DefaultFaceTemplate(), {}).Track(mem, pts);
  const auto e = testing::Errors(tr, km.truth);
  TrackOptions off;
  off.use_springs = false;
  const Tracks tr0 = MeshTracker(DefaultFaceTemplate(), off).Track(mem, pts);
  const auto e0 = testing::Errors(tr0, km.truth);
  std::printf("known motion, GRID face: springs mean %.3f max %.3f px; no springs mean %.3f max %.3f px\n",
              e.mean, e.max, e0.mean, e0.max);
  EXPECT_LE(e.mean, 0.5);
  EXPECT_LE(e.max, 2.0);
}

}  // namespace
}  // namespace vox::track
