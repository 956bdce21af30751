// Frame sources give the BGR frame beside the gray one (or none, for gray memory frames), in
// place for video files and shared for memory frames.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "track/frame_source.h"
#include "support/synthetic_face.h"
#include "track/track_test_util.h"

namespace vox::track {
namespace {

double MaxAbsDiff(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_INF); }

TEST(FrameSource, GrayMemoryFramesHaveNoColour) {
  cv::Mat g(4, 5, CV_8UC1, cv::Scalar(7));
  MemoryFrameSource src({g, g}, 25);
  EXPECT_FALSE(src.has_colour());
  cv::Mat gray, bgr(2, 2, CV_8UC3);
  double t = -1;
  ASSERT_TRUE(src.Next(&gray, &bgr, &t));
  EXPECT_TRUE(bgr.empty());
  EXPECT_EQ(gray.data, g.data) << "memory frames are shared, not copied";
  EXPECT_EQ(t, 0);
  ASSERT_TRUE(src.Next(&gray, &t));  // the gray-only call still works
  EXPECT_DOUBLE_EQ(t, 1.0 / 25);
  EXPECT_FALSE(src.Next(&gray, &bgr, &t));
  src.Rewind();
  EXPECT_TRUE(src.Next(&gray, &t));
}

TEST(FrameSource, ColourMemoryFramesGiveBothImages) {
  const cv::Mat c = DrawSyntheticFace({360, 288}, {110, 50, 140, 160}, 7).bgr;
  MemoryFrameSource src({c, c}, 25);
  EXPECT_TRUE(src.has_colour());
  cv::Mat gray, bgr, want;
  double t = 0;
  ASSERT_TRUE(src.Next(&gray, &bgr, &t));
  cv::cvtColor(c, want, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(bgr.data, c.data);
  ASSERT_EQ(gray.type(), CV_8UC1);
  EXPECT_EQ(MaxAbsDiff(gray, want), 0);
}

TEST(FrameSourceShared, VideoFileGivesColourInPlace) {
  const std::string clip = testing::GridClip("bbaf2n");
  if (clip.empty()) GTEST_SKIP() << "../shared not present";
  VideoFileSource src(clip);
  cv::Mat gray, bgr, want;
  double t = 0;
  ASSERT_TRUE(src.Next(&gray, &bgr, &t));
  ASSERT_EQ(bgr.type(), CV_8UC3);
  ASSERT_EQ(bgr.size(), gray.size());
  cv::cvtColor(bgr, want, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(MaxAbsDiff(gray, want), 0) << "the gray frame is the colour frame's";
  const uchar *g0 = gray.data, *b0 = bgr.data;
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(src.Next(&gray, &bgr, &t));
  EXPECT_EQ(gray.data, g0) << "refilled in place";
  EXPECT_EQ(bgr.data, b0) << "refilled in place";
}

}  // namespace
}  // namespace vox::track
