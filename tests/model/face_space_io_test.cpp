#include "model/face_space_io.h"

#include <gtest/gtest.h>

#include <random>

#include "core/error.h"

namespace vox::model {
namespace {

face::FaceSpace SampleSpace() {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd clip(40, 6);
  for (int t = 0; t < 40; ++t)
    for (int c = 0; c < 6; ++c) clip(t, c) = 100 + 10 * c + n(rng) * (c + 1);
  return face::FaceSpace::Fit({clip}, {"chin", "mouth_l", "mouth_r"}, face::PcaOptions{});
}

TEST(FaceSpaceIo, RoundTripsBitExactly) {
  const face::FaceSpace space = SampleSpace();
  ModelWriter w;
  PutFaceSpace(w, "face", space);
  const ModelReader r = ModelReader::Parse(w.Serialize(), "m.vxf");
  const face::FaceSpace back = GetFaceSpace(r, "face");
  EXPECT_EQ(back.point_names(), space.point_names());
  EXPECT_EQ(back.pca().basis(), space.pca().basis());
  EXPECT_EQ(back.mean_face(), space.mean_face());
  EXPECT_EQ(back.pca().variances(), space.pca().variances());
  EXPECT_EQ(back.pca().total_variance(), space.pca().total_variance());
}

TEST(FaceSpaceIo, MissingOrInconsistentSectionsNameTheFile) {
  ModelWriter w;
  PutFaceSpace(w, "face", SampleSpace());
  const ModelReader r = ModelReader::Parse(w.Serialize(), "m.vxf");
  try {
    GetFaceSpace(r, "other");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "m.vxf: section 'other.points' missing");
  }
  // A face space whose names disagree with its PCA dimension.
  const face::FaceSpace s = SampleSpace();
  ModelWriter bad;
  bad.Put("f.points", std::string("chin\nmouth_l"));
  bad.Put("f.pca.mean", Eigen::MatrixXd(s.pca().mean()));
  bad.Put("f.pca.basis", s.pca().basis());
  bad.Put("f.pca.variances", Eigen::MatrixXd(s.pca().variances()));
  bad.Put("f.pca.total", Eigen::MatrixXd::Constant(1, 1, s.pca().total_variance()));
  try {
    GetFaceSpace(ModelReader::Parse(bad.Serialize(), "m.vxf"), "f");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(DescribeException(e).rfind("m.vxf: face space 'f': face space: PCA has dimension 6", 0), 0u)
        << DescribeException(e);
  }
}

}  // namespace
}  // namespace vox::model
