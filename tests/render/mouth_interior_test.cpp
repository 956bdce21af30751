// The painted mouth interior: nothing at or below the reference's opening, the mouth's colour
// inside a wider one, a dark reference interior sampled, a bright one (lips) not.
#include "render/mouth_interior.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace vox::render {
namespace {

// An inner-lip ring: corners at x 40 / 80 on row 50, the lips `gap` px apart in the middle.
std::vector<cv::Point2f> Ring(float gap) {
  return {{40, 50}, {50, 50 - gap / 4}, {60, 50 - gap / 2}, {70, 50 - gap / 4},
          {80, 50}, {70, 50 + gap / 4}, {60, 50 + gap / 2}, {50, 50 + gap / 4}};
}

TEST(MouthInterior, PaintsOnlyAnOpeningWiderThanTheReferences) {
  const cv::Mat face(100, 120, CV_8UC3, cv::Scalar(120, 140, 200));
  const MouthInterior mouth(face, Ring(1));
  EXPECT_EQ(mouth.colour(), MouthInteriorOptions{}.default_colour) << "a closed reference has no inside to sample";
  cv::Mat frame = face.clone(), scratch;
  mouth.Draw(Ring(1), frame, scratch);
  EXPECT_EQ(cv::norm(frame, face, cv::NORM_INF), 0) << "the reference's own opening is left alone";
  mouth.Draw(Ring(10), frame, scratch);
  const cv::Vec3b centre = frame.at<cv::Vec3b>(50, 60), outside = frame.at<cv::Vec3b>(20, 60);
  EXPECT_LT(centre[0] + centre[1] + centre[2], 250) << "dark inside";
  EXPECT_EQ(outside, cv::Vec3b(120, 140, 200)) << "nothing outside the lips";
}

TEST(MouthInterior, SamplesADarkReferenceInteriorButNotLips) {
  cv::Mat open(100, 120, CV_8UC3, cv::Scalar(120, 140, 200));
  open(cv::Rect(40, 45, 41, 11)).setTo(cv::Scalar(20, 25, 45));
  EXPECT_NEAR(MouthInterior(open, Ring(8)).colour()[2], 45, 1);
  const cv::Mat lips(100, 120, CV_8UC3, cv::Scalar(110, 120, 190));
  EXPECT_EQ(MouthInterior(lips, Ring(8)).colour(), MouthInteriorOptions{}.default_colour);
}

TEST(MouthInterior, BadArgumentsAreErrors) {
  const cv::Mat face(100, 120, CV_8UC3, cv::Scalar(0));
  EXPECT_THROW(MouthInterior(face, std::vector<cv::Point2f>{{1, 1}, {2, 2}}), Error);
  EXPECT_THROW(MouthInterior(cv::Mat(), Ring(2)), Error);
  const MouthInterior mouth(face, Ring(2));
  cv::Mat frame = face.clone(), scratch;
  std::vector<cv::Point2f> nan = Ring(4);
  nan[2].y = std::nanf("");
  EXPECT_THROW(mouth.Draw(nan, frame, scratch), Error);
  EXPECT_NEAR(PolygonArea(std::vector<cv::Point2f>{{0, 0}, {4, 0}, {4, 3}}), 6.0, 1e-9);
}

}  // namespace
}  // namespace vox::render
