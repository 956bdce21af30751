#include "model/voxface_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/atomic_file.h"
#include "core/error.h"
#include "model/model_reader.h"
#include "model/model_writer.h"

namespace vox::model {
namespace {

namespace fs = std::filesystem;

hmm::GaussianHmm RandomHmm(int n, int d, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.1, 1.0);
  hmm::GaussianHmm m;
  m.initial = Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng); });
  m.initial /= m.initial.sum();
  m.transition = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return u(rng); });
  m.transition(0, n - 1) = 0;  // an extinct transition must survive the round trip
  for (int i = 0; i < n; ++i) m.transition.row(i) /= m.transition.row(i).sum();
  for (int i = 0; i < n; ++i) {
    const Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(d, d, [&] { return u(rng) - 0.5; });
    m.outputs.push_back({Eigen::VectorXd::NullaryExpr(d, [&] { return u(rng) * 10; }),
                         a * a.transpose() + 0.5 * Eigen::MatrixXd::Identity(d, d)});
  }
  return m;
}

VoxfaceModel SampleModel() {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0, 1);
  Eigen::MatrixXd clip(60, 8);
  for (int t = 0; t < 60; ++t)
    for (int c = 0; c < 8; ++c) clip(t, c) = 50 + 7 * c + g(rng) * (c + 1);
  VoxfaceModel m;
  m.frame_rate.num = 30000;
  m.frame_rate.den = 1001;
  m.mesh_edges = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  m.face_space = face::FaceSpace::Fit({clip}, {"jaw", "lip_top", "lip_bottom", "corner_l"},
                                      face::PcaOptions{});
  m.feature_config = {{"set", "rasta-plp,energy"}, {"lpc_order", 12}, {"deltas", false}};
  m.feature_columns = {"a", "b", "c"};
  m.facial = RandomHmm(4, 2 * m.face_space.components(), rng);
  m.vocal = RandomHmm(4, 3, rng);
  m.vocal.initial = m.facial.initial;
  m.vocal.transition = m.facial.transition;
  m.remap = "soft";
  m.reference_png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 1, 2, 3, 0, 255};
  m.reference_points = Eigen::MatrixXd::NullaryExpr(4, 2, [&] { return 100 + g(rng); });
  m.provenance = {{"clips", {"s1/a.mpg"}}, {"seed", 1}};
  return m;
}

fs::path TempPath(const std::string& name) {
  return fs::temp_directory_path() / ("voxface_model_test_" + name);
}

std::string LoadError(const fs::path& path) {
  try {
    LoadModel(path);
  } catch (const std::exception& e) {
    return DescribeException(e);
  }
  return "";
}

TEST(VoxfaceModel, RoundTripsEveryFieldExactly) {
  const VoxfaceModel m = SampleModel();
  const fs::path path = TempPath("roundtrip.vxf");
  SaveModel(m, path);
  const VoxfaceModel b = LoadModel(path);
  EXPECT_EQ(b.frame_rate.num, 30000);
  EXPECT_EQ(b.frame_rate.den, 1001);
  EXPECT_EQ(b.mesh_edges, m.mesh_edges);
  EXPECT_EQ(b.face_space.point_names(), m.face_space.point_names());
  EXPECT_EQ(b.face_space.pca().basis(), m.face_space.pca().basis());
  EXPECT_EQ(b.face_space.mean_face(), m.face_space.mean_face());
  EXPECT_EQ(b.feature_config, m.feature_config);
  EXPECT_EQ(b.feature_columns, m.feature_columns);
  for (const auto& [x, y] : {std::pair{&m.facial, &b.facial}, std::pair{&m.vocal, &b.vocal}}) {
    EXPECT_EQ(x->initial, y->initial);
    EXPECT_EQ(x->transition, y->transition);
    ASSERT_EQ(x->outputs.size(), y->outputs.size());
    for (std::size_t i = 0; i < x->outputs.size(); ++i) {
      EXPECT_EQ(x->outputs[i].mean, y->outputs[i].mean);
      EXPECT_EQ(x->outputs[i].covariance, y->outputs[i].covariance);
    }
  }
  EXPECT_EQ(b.remap, "soft");
  EXPECT_EQ(b.reference_png, m.reference_png);
  EXPECT_EQ(b.reference_points, m.reference_points);
  EXPECT_EQ(b.provenance, m.provenance);
  fs::remove(path);
}

TEST(VoxfaceModel, RoundTripsWithoutReferenceImage) {
  VoxfaceModel m = SampleModel();
  m.reference_png.clear();
  m.reference_points.resize(0, 0);
  const fs::path path = TempPath("noimage.vxf");
  SaveModel(m, path);
  const VoxfaceModel b = LoadModel(path);
  EXPECT_TRUE(b.reference_png.empty());
  EXPECT_EQ(b.reference_points.size(), 0);
  fs::remove(path);
}

TEST(VoxfaceModel, ValidateNamesTheInconsistency) {
  const auto message = [](const VoxfaceModel& m) {
    try {
      m.Validate();
    } catch (const std::exception& e) {
      return DescribeException(e);
    }
    return std::string();
  };
  EXPECT_EQ(message(SampleModel()), "");
  VoxfaceModel m = SampleModel();
  m.vocal.transition = m.vocal.transition.transpose().eval();
  for (int i = 0; i < m.vocal.States(); ++i) m.vocal.transition.row(i) /= m.vocal.transition.row(i).sum();
  EXPECT_NE(message(m).find("does not share the facial HMM"), std::string::npos) << message(m);
  m = SampleModel();
  m.feature_columns.pop_back();
  EXPECT_NE(message(m).find("3 dimensions for 2 audio feature columns"), std::string::npos);
  m = SampleModel();
  m.mesh_edges.push_back({1, 9});
  EXPECT_NE(message(m).find("mesh edge 4"), std::string::npos);
  m = SampleModel();
  m.reference_png[1] = 'X';
  EXPECT_NE(message(m).find("not a PNG"), std::string::npos);
  m = SampleModel();
  m.reference_points.conservativeResize(3, 2);
  EXPECT_NE(message(m).find("reference points are 3 x 2, expected 4 x 2"), std::string::npos);
  m = SampleModel();
  m.remap = "fuzzy";
  EXPECT_NE(message(m).find("remap 'fuzzy'"), std::string::npos);
  m = SampleModel();
  m.facial.outputs.pop_back();
  EXPECT_NE(message(m).find("model facial HMM"), std::string::npos);
  // SaveModel refuses an invalid model and leaves no file.
  const fs::path path = TempPath("invalid.vxf");
  fs::remove(path);
  EXPECT_THROW(SaveModel(m, path), Error);
  EXPECT_FALSE(fs::exists(path));
  // Found by fuzz_model_animate: 1/70368744177664001 fps passed as "positive" and overflowed the
  // animator's sample_rate * den (signed overflow); any term past 2^31 - 1 or a rate over 1000 fps
  // is refused at load.
  for (const Rational r : {Rational{1, 70368744177664001}, Rational{2147483648, 2147483647}, Rational{1001, 1},
                           Rational{0, 1}, Rational{25, -1}}) {
    m = SampleModel();
    m.frame_rate = r;
    EXPECT_NE(message(m).find("is not a frame rate"), std::string::npos) << r.num << "/" << r.den;
  }
  m = SampleModel();
  m.frame_rate = {2147483647, 2147484};  // the largest terms, just under 1000 fps
  EXPECT_EQ(message(m), "");
}

TEST(VoxfaceModel, TruncatedCorruptAndMissingFilesGiveOneLineErrors) {
  const fs::path path = TempPath("damage.vxf");
  SaveModel(SampleModel(), path);
  const std::string image = ReadFile(path);
  const fs::path bad = TempPath("damaged.vxf");
  WriteFileAtomically(bad, image.substr(0, image.size() / 2));
  EXPECT_NE(LoadError(bad).find("truncated"), std::string::npos) << LoadError(bad);
  std::string flipped = image;
  flipped[image.size() / 2] = static_cast<char>(flipped[image.size() / 2] ^ 0x20);
  WriteFileAtomically(bad, flipped);
  EXPECT_NE(LoadError(bad).find("checksum mismatch"), std::string::npos) << LoadError(bad);
  std::string version = image;
  version[8] = 2;
  WriteFileAtomically(bad, version);
  EXPECT_NE(LoadError(bad).find("version 2 is not supported"), std::string::npos)
      << LoadError(bad);
  WriteFileAtomically(bad, "RIFF....WAVEfmt ");
  EXPECT_NE(LoadError(bad).find("not a voxface model"), std::string::npos) << LoadError(bad);
  fs::remove(bad);
  EXPECT_NE(LoadError(bad).find(bad.string()), std::string::npos);
  fs::remove(path);
}

TEST(VoxfaceModel, MissingSectionIsNamed) {
  // A container with everything but the vocal HMM's covariances.
  const fs::path path = TempPath("sections.vxf");
  SaveModel(SampleModel(), path);
  const ModelReader full = ModelReader::Load(path);
  ModelWriter w;
  for (const std::string& name : full.Names()) {
    if (name == "hmm.vocal.covariances") continue;
    switch (full.TypeOf(name)) {
      case SectionType::kMatrixF64: w.Put(name, full.GetMatrix(name)); break;
      case SectionType::kVectorI64: w.PutInts(name, full.GetInts(name)); break;
      case SectionType::kString: w.Put(name, full.GetString(name)); break;
      case SectionType::kJson: w.PutJson(name, full.GetJson(name)); break;
      case SectionType::kBytes: w.PutBytes(name, full.GetBytes(name)); break;
    }
  }
  w.Save(path);
  EXPECT_EQ(LoadError(path), path.string() + ": section 'hmm.vocal.covariances' missing");
  // Another schema is refused by name.
  ModelWriter other;
  other.PutInts("model.schema", {7});
  other.Save(path);
  EXPECT_NE(LoadError(path).find("model schema 7 is not supported"), std::string::npos);
  fs::remove(path);
}

}  // namespace
}  // namespace vox::model
