// The `--init points.json` reader (track/face_init.h): names map to template indices, two or
// more points place the whole template by a similarity and keep the given ones exactly, and every
// malformed file is one line naming the file and the problem.
#include <gtest/gtest.h>

#include <string>

#include <opencv2/core.hpp>

#include "core/error.h"
#include "track/mesh/face_init.h"
#include "track/face_template.h"

namespace vox::track {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseInitPoints(text, "p.json", DefaultFaceTemplate());
  } catch (const Error& e) {
    return DescribeException(e);
  }
  return "";
}

TEST(InitPoints, GivenPointsPlaceTheTemplateAndStayExact) {
  const FaceTemplate& face = DefaultFaceTemplate();
  const auto given = ParseInitPoints(R"({"eye_l_outer": [100, 80], "eye_r_outer": [160, 80],
                                         "chin": [130.5, 170]})", "p.json", face);
  ASSERT_EQ(static_cast<int>(given.size()), face.size());
  const int chin = face.Find("chin"), nose = face.Find("nose_tip");
  ASSERT_TRUE(given[chin].has_value());
  EXPECT_FALSE(given[nose].has_value());
  const auto points = PlaceInitPoints(given, cv::Mat(), face, {});
  EXPECT_EQ(points[chin], cv::Point2d(130.5, 170));
  // The nose lies between the eyes and the chin, as on the template.
  EXPECT_GT(points[nose].x, 100);
  EXPECT_LT(points[nose].x, 160);
  EXPECT_GT(points[nose].y, 80);
  EXPECT_LT(points[nose].y, 170);
}

TEST(InitPoints, MalformedFilesNameTheFileAndTheProblem) {
  EXPECT_EQ(ErrorOf("[1, 2]"), "reading p.json: expected an object mapping point names to [x, y]");
  EXPECT_EQ(ErrorOf(R"({"ear": [1, 2]})"), "reading p.json: unknown point name 'ear'");
  EXPECT_EQ(ErrorOf(R"({"chin": [1]})"), "reading p.json: point 'chin' must be [x, y] in pixels");
  EXPECT_NE(ErrorOf(R"({"chin": [1e999, 2]})").find("reading p.json: not valid JSON"), std::string::npos);
  // Finite but past any frame (names are read in sorted order): the fuzzer's input, whose template similarity overflowed to Inf.
  EXPECT_EQ(ErrorOf(R"({"mouth_r": [1e308, 0], "mouth_l": [-1e308, 0]})"),
            "reading p.json: point 'mouth_l' is [-1e+308, 0], outside any frame (|x| and |y| must be "
            "under 1000000 pixels)");
  EXPECT_NE(ErrorOf("{").find("reading p.json: not valid JSON"), std::string::npos);
}

}  // namespace
}  // namespace vox::track
