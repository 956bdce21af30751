// The lip channel: the channels are what they say and make the lips stand out, the mouth
// region's pyramid lines up with the full frame's, and gray-only input tracks exactly as with
// the lip channel turned off.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "track/frame_source.h"
#include "track/mesh/lip_channel.h"
#include "track/mesh/mesh_tracker.h"
#include "support/synthetic_face.h"
#include "track/track_test_util.h"

namespace vox::track {
namespace {

constexpr LipChannel kAll[] = {LipChannel::kGray, LipChannel::kRedGreen, LipChannel::kChromaR, LipChannel::kLabA};

const SyntheticFace& Face() {
  static const SyntheticFace f = DrawSyntheticFace({360, 288}, {110, 50, 140, 160}, 7);
  return f;
}

double MaxAbsDiff(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_INF); }

TEST(LipChannel, NamesAndLipPoints) {
  for (LipChannel c : kAll) EXPECT_EQ(ParseLipChannel(LipChannelName(c)), c);
  EXPECT_THROW(ParseLipChannel("hue"), Error);
  EXPECT_TRUE(IsLipPoint("mouth_l"));
  EXPECT_TRUE(IsLipPoint("lip_inner_upper_mid"));
  EXPECT_FALSE(IsLipPoint("chin"));
  EXPECT_FALSE(IsLipPoint("nose_lip"));
}

// The formulas, pixel by pixel: gray as cv::cvtColor, a* as OpenCV's float L*a*b*, R/G as
// written, and lips well above skin in every colour channel.
TEST(LipChannel, ChannelsMatchTheirDefinitions) {
  const cv::Mat& c = Face().bgr;
  const cv::Rect all(0, 0, c.cols, c.rows);
  cv::Mat ch, gray, lab;
  ComputeLipChannel(c, all, LipChannel::kGray, &ch);
  cv::cvtColor(c, gray, cv::COLOR_BGR2GRAY);
  gray.convertTo(gray, CV_32F);
  EXPECT_LT(MaxAbsDiff(ch, gray), 0.51) << "cvtColor rounds to 8 bits";
  ComputeLipChannel(c, all, LipChannel::kLabA, &ch);
  cv::Mat f;
  c.convertTo(f, CV_32FC3, 1.0 / 255);
  cv::cvtColor(f, lab, cv::COLOR_BGR2Lab);
  cv::Mat a;
  cv::extractChannel(lab, a, 1);
  // OpenCV tabulates its own cube root; the two differ most (0.35 a*) on the darkest pixels.
  EXPECT_LT(MaxAbsDiff(ch, 100 + 3.5 * (a - 14)), 3.5 * 0.5) << "a* within 0.5";
  ComputeLipChannel(c, all, LipChannel::kRedGreen, &ch);
  const cv::Vec3b px = c.at<cv::Vec3b>(100, 180);
  EXPECT_NEAR(ch.at<float>(100, 180), 100 + 120 * ((px[2] + 10.0) / (px[1] + 10.0) - 1.35), 1e-3);
  // Lips (the polygon of the lip points, drawn reddish) against the skin just above the mouth.
  const FaceTemplate& face = DefaultFaceTemplate();
  const cv::Point2d lip = Face().points[face.Find("lip_lower_mid")], up = Face().points[face.Find("lip_upper_mid")];
  const cv::Point2d nose = Face().points[face.Find("nose_tip")];
  const cv::Rect lip_box(static_cast<int>(lip.x) - 4, static_cast<int>(lip.y) - 4, 8, 3);
  const cv::Rect skin_box(static_cast<int>(nose.x) - 4, static_cast<int>(0.5 * (nose.y + up.y)), 8, 3);
  for (LipChannel k : {LipChannel::kRedGreen, LipChannel::kChromaR, LipChannel::kLabA}) {
    ComputeLipChannel(c, all, k, &ch);
    EXPECT_GT(cv::mean(ch(lip_box))[0] - cv::mean(ch(skin_box))[0], 30) << LipChannelName(k);
  }
}

// The mouth region's pyramid is the full frame's pyramid, cut out: its origin sits on the
// coarsest grid, so away from the region's border every level agrees.
TEST(LipChannel, RegionPyramidLinesUpWithTheFrame) {
  const cv::Mat& c = Face().bgr;
  const FaceTemplate& face = DefaultFaceTemplate();
  std::vector<cv::Point2d> lips;
  for (int i = 0; i < face.size(); ++i)
    if (IsLipPoint(face.points[i].name)) lips.push_back(Face().points[i] + cv::Point2d(3.3, -1.7));
  LipChannelPyramid roi;
  roi.Reset(c.size(), lips, 30, 3);
  roi.Build(c, LipChannel::kLabA, lips);
  EXPECT_EQ(roi.roi().x % 4, 0);
  EXPECT_EQ(roi.roi().y % 4, 0);
  EXPECT_LE(roi.roi().width, c.cols);
  cv::Mat whole;
  ComputeLipChannel(c, {0, 0, c.cols, c.rows}, LipChannel::kLabA, &whole);
  Pyramid full;
  BuildPyramid(whole, 3, &full);
  for (int l = 0; l < 3; ++l) {
    const cv::Point2d o = roi.ToLevel({0, 0}, l) * -1;  // the region's origin at level l
    const int border = 4;
    const cv::Mat& got = roi.level(l);
    const cv::Rect inner(border, border, got.cols - 2 * border, got.rows - 2 * border);
    const cv::Rect in_full(static_cast<int>(o.x) + border, static_cast<int>(o.y) + border, inner.width, inner.height);
    EXPECT_LT(MaxAbsDiff(got(inner), full.levels[l](in_full)), 1e-3) << "level " << l;
  }
  // The region follows the points and keeps its size (buffers reused).
  const cv::Size size = roi.roi().size();
  const uchar* data = roi.level(0).data;
  for (cv::Point2d& p : lips) p += cv::Point2d(9, 5);
  roi.Build(c, LipChannel::kLabA, lips);
  EXPECT_EQ(roi.roi().size(), size);
  EXPECT_EQ(roi.level(0).data, data);
}

// Gray-only frames: the lip points fall back to gray, exactly as with the channel turned off.
TEST(LipChannel, GrayFramesTrackAsTheChannelOff) {
  const SyntheticFace& f = Face();
  const KnownMotion km = MakeKnownMotion(f.bgr, f.points, DefaultFaceTemplate(), 12, 3.0, 5);
  TrackOptions on, off;
  off.lip_channel = LipChannel::kGray;
  MemoryFrameSource gray(km.gray, 25), colour(km.bgr, 25);
  const Tracks a = MeshTracker(DefaultFaceTemplate(), on).Track(gray, f.points);
  const Tracks b = MeshTracker(DefaultFaceTemplate(), off).Track(colour, f.points);
  const Tracks c = MeshTracker(DefaultFaceTemplate(), on).Track(colour, f.points);
  EXPECT_EQ((a.x - b.x).cwiseAbs().maxCoeff(), 0);
  EXPECT_EQ((a.y - b.y).cwiseAbs().maxCoeff(), 0);
  EXPECT_EQ((a.conf - b.conf).cwiseAbs().maxCoeff(), 0);
  EXPECT_GT((a.y - c.y).cwiseAbs().maxCoeff(), 0) << "with colour, the lip points see another channel";
}

}  // namespace
}  // namespace vox::track
