// voxface::Model: the embedded default, loading from a file and from bytes, and the errors.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "api/api_test_util.h"

namespace voxface {
namespace {

std::string DefaultModelFileBytes() {
  std::ifstream f(std::string(VOX_SOURCE_DIR) + "/models/default.vxf", std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

using testing::ErrorOf;

TEST(ApiModel, DefaultProperties) {
  const Model m = Model::Default();
  EXPECT_EQ(m.name(), "<default>");
  EXPECT_EQ(m.fps().num, 25);
  EXPECT_EQ(m.fps().den, 1);
  EXPECT_DOUBLE_EQ(m.fps().value(), 25.0);
  ASSERT_EQ(m.point_names().size(), 68u);
  for (const std::string& name : m.point_names()) EXPECT_FALSE(name.empty());
  EXPECT_GT(m.components(), 0);
  EXPECT_GT(m.states(), 1);
  // The GRID credit travels inside the model (models/ATTRIBUTION.md).
  EXPECT_NE(m.provenance_json().find("data_credit"), std::string::npos);
  EXPECT_EQ(Version(), "0.1.0");
}

TEST(ApiModel, DefaultIsParsedOnceAndShared) {
  EXPECT_EQ(&Model::Default().point_names(), &Model::Default().point_names());
}

TEST(ApiModel, LoadMissingFileNamesIt) {
  const std::string path = (testing::Scratch() / "no_such_model.vxf").string();
  const std::string what = ErrorOf([&] { Model::Load(path); });
  EXPECT_NE(what.find(path), std::string::npos) << what;
}

TEST(ApiModel, LoadCorruptFileNamesIt) {
  const auto path = testing::Scratch() / "corrupt.vxf";
  std::ofstream(path, std::ios::binary) << "VXF? certainly not a model";
  const std::string what = ErrorOf([&] { Model::Load(path.string()); });
  EXPECT_NE(what.find(path.string()), std::string::npos) << what;
}

TEST(ApiModel, LoadTruncatedFileNamesIt) {
  const std::string bytes = DefaultModelFileBytes();
  const auto path = testing::Scratch() / "truncated.vxf";
  std::ofstream(path, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const std::string what = ErrorOf([&] { Model::Load(path.string()); });
  EXPECT_NE(what.find(path.string()), std::string::npos) << what;
}

TEST(ApiModel, FromBytesOfTheDefaultFileAnimatesAsDefault) {
  const std::string bytes = DefaultModelFileBytes();
  ASSERT_FALSE(bytes.empty());
  const Model m = Model::FromBytes(bytes.data(), bytes.size(), "copy.vxf");
  EXPECT_EQ(m.name(), "copy.vxf");
  EXPECT_EQ(m.point_names(), Model::Default().point_names());
  const std::vector<float> audio = testing::Tone(16000, 1, 1.0);
  const Motion a = Animator(m).Animate(audio.data(), audio.size(), 16000);
  const Motion b = Animator(Model::Default()).Animate(audio.data(), audio.size(), 16000);
  EXPECT_EQ(a.points(), b.points());
  EXPECT_EQ(a.states(), b.states());
}

TEST(ApiModel, LoadOfTheFileEqualsDefault) {
  const Model m = Model::Load(std::string(VOX_SOURCE_DIR) + "/models/default.vxf");
  EXPECT_EQ(m.components(), Model::Default().components());
  EXPECT_EQ(m.provenance_json(), Model::Default().provenance_json());
}

TEST(ApiModel, FromBadBytesNamesTheGivenName) {
  const std::string bytes = DefaultModelFileBytes();
  EXPECT_NE(ErrorOf([&] { Model::FromBytes(bytes.data(), 100, "cut.vxf"); }).find("cut.vxf"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { Model::FromBytes(nullptr, 10, "null.vxf"); }).find("null.vxf"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { Model::FromBytes("", 0); }).find("<memory>"), std::string::npos);
}

TEST(ApiModel, CopiesShareTheData) {
  const Model a = Model::Default();
  const Model b = a;  // NOLINT(performance-unnecessary-copy-initialization): the copy is the point
  EXPECT_EQ(&a.point_names(), &b.point_names());
}

TEST(ApiModel, ToBytesIsTheFileAndSaveRoundTrips) {
  // Serialisation is deterministic: the embedded model's bytes are the file it was built from.
  const std::string file = DefaultModelFileBytes();
  const std::string bytes = Model::Default().ToBytes();
  ASSERT_EQ(bytes.size(), file.size());
  EXPECT_TRUE(bytes == file);
  const std::string path = ::testing::TempDir() + "/api_model_save.vxf";
  Model::Default().Save(path);
  const Model back = Model::Load(path);
  EXPECT_EQ(back.ToBytes(), bytes);
  EXPECT_EQ(back.point_names(), Model::Default().point_names());
  // A folder that does not exist: the error names the path.
  const std::string bad = ::testing::TempDir() + "/no-such-dir/m.vxf";
  EXPECT_NE(ErrorOf([&] { Model::Default().Save(bad); }).find(bad), std::string::npos);
}

}  // namespace
}  // namespace voxface
