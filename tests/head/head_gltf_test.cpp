// The glTF file read back byte by byte: a valid .glb container, accessors where the JSON says,
// and — the point of it — every frame's weights times the targets reproduce the head the motion
// poses (Head::Pose), in glTF's frame, to float precision.
#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/base64.h"
#include "core/error.h"
#include "face/ibug68_names.h"
#include "export/head_gltf.h"
#include "head_test_util.h"

namespace vox::head {
namespace {

using testing::DefaultHead;
using testing::DefaultModel;
using testing::PointIndex;
using testing::ReferenceFrame;

// 40 frames: the jaw opens and closes twice, the mouth widens once; a made-up "jawOpen"
// control follows the opening and "mouthSmile" the widening.
// The frames live in `points`, which the clip points to.
HeadClip MouthClip(Eigen::MatrixXd& points) {
  HeadClip c;
  c.fps = 25;
  const Eigen::RowVectorXd ref = ReferenceFrame(DefaultModel());
  const int T = 40;
  points = ref.replicate(T, 1);
  c.points = &points;
  c.blendshapes.resize(T, 2);
  c.blendshape_names = {"jawOpen", "mouthSmile"};
  const auto& names = face::Ibug68Names();
  for (int t = 0; t < T; ++t) {
    const double open = 0.5 - 0.5 * std::cos(2 * 3.14159265358979 * t / 20.0);
    const double wide = std::max(0.0, std::sin(3.14159265358979 * t / 40.0));
    for (const int i : {5, 6, 7, 8, 9, 10, 11, 55, 56, 57, 58, 59, 65, 66, 67}) points(t, 2 * PointIndex(names[i]) + 1) += 9 * open;
    points(t, 2 * PointIndex("mouth_l")) -= 4 * wide;
    points(t, 2 * PointIndex("mouth_r")) += 4 * wide;
    c.blendshapes(t, 0) = open;
    c.blendshapes(t, 1) = 0.8 * wide * wide;  // not linear in the motion: the modes take the rest
  }
  return c;
}

struct Glb {
  nlohmann::json json;
  std::string bin;
};

Glb ParseGlb(const std::string& bytes) {
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  EXPECT_EQ(u32(4), 2u);
  EXPECT_EQ(u32(8), bytes.size());
  const std::uint32_t json_length = u32(12);
  EXPECT_EQ(bytes.substr(16, 4), "JSON");
  EXPECT_EQ(json_length % 4, 0u);
  Glb g;
  g.json = nlohmann::json::parse(bytes.substr(20, json_length));
  const std::size_t bin_at = 20 + json_length;
  EXPECT_EQ(bytes.substr(bin_at + 4, 4), std::string("BIN\0", 4));
  g.bin = bytes.substr(bin_at + 8, u32(bin_at));
  return g;
}

std::vector<float> Floats(const Glb& g, int accessor) {
  const auto& a = g.json["accessors"][accessor];
  const auto& v = g.json["bufferViews"][a["bufferView"].get<int>()];
  EXPECT_EQ(a["componentType"], 5126);
  const int per = a["type"] == "VEC3" ? 3 : a["type"] == "VEC2" ? 2 : 1;
  std::vector<float> out(a["count"].get<std::size_t>() * static_cast<std::size_t>(per));
  EXPECT_EQ(v["byteLength"].get<std::size_t>(), out.size() * 4);
  std::memcpy(out.data(), g.bin.data() + v["byteOffset"].get<std::size_t>(), out.size() * 4);
  return out;
}

std::string Write(const HeadClip& clip, bool binary) {
  exporting::GltfOptions o;
  o.binary = binary;
  std::ostringstream out;
  exporting::WriteHeadGltf(DefaultHead(), DefaultModel().reference_png, clip, o, out);
  return out.str();
}

TEST(HeadGltf, WeightsTimesTargetsReproduceEveryFrame) {
  Eigen::MatrixXd points;
  const HeadClip clip = MouthClip(points);
  const Glb g = ParseGlb(Write(clip, true));
  const auto& mesh = g.json["meshes"][0];
  EXPECT_EQ(g.json["nodes"][0]["name"], "voxface_head");
  ASSERT_EQ(mesh["primitives"].size(), 2u);
  const std::vector<std::string> names = mesh["extras"]["targetNames"];
  ASSERT_GE(names.size(), 3u);
  EXPECT_EQ(names[0], "jawOpen");
  EXPECT_EQ(names[1], "mouthSmile");
  EXPECT_EQ(names[2].substr(0, 4), "mode");
  const auto& prim = mesh["primitives"][0];
  ASSERT_EQ(prim["targets"].size(), names.size());
  EXPECT_EQ(mesh["primitives"][1]["targets"], prim["targets"]);
  const std::vector<float> base = Floats(g, prim["attributes"]["POSITION"]);
  std::vector<std::vector<float>> targets;
  for (const auto& t : prim["targets"]) targets.push_back(Floats(g, t["POSITION"]));
  const auto& sampler = g.json["animations"][0]["samplers"][0];
  EXPECT_EQ(sampler["interpolation"], "LINEAR");
  const std::vector<float> times = Floats(g, sampler["input"]);
  const std::vector<float> weights = Floats(g, sampler["output"]);
  ASSERT_EQ(times.size(), 40u);
  ASSERT_EQ(weights.size(), 40u * names.size());
  EXPECT_FLOAT_EQ(times[25], 1.0f);
  for (const float w : weights) EXPECT_TRUE(w >= 0.0f && w <= 1.0f) << w;
  EXPECT_FLOAT_EQ(weights[10 * names.size()], static_cast<float>(clip.blendshapes(10, 0)));

  // glTF's frame from the file's own base and the head's rest: the same affine map.
  const Head& h = DefaultHead();
  const double per_metre = 100 * h.scale;
  const MorphTargets morph = ComputeMorphTargets(h, clip);
  const Eigen::RowVector3d origin(morph.base.col(0).head(h.face_vertices).mean(),
                                  morph.base.col(1).head(h.face_vertices).mean(),
                                  morph.base.col(2).head(h.face_vertices).mean());
  double worst = 0;
  Eigen::MatrixX3d posed;
  for (int t = 0; t < 40; ++t) {
    h.Pose(points.row(t), posed);
    for (int v = 0; v < h.vertices(); ++v) {
      for (int c = 0; c < 3; ++c) {
        double x = base[3 * v + c];
        for (std::size_t k = 0; k < names.size(); ++k) x += weights[t * names.size() + k] * targets[k][3 * v + c];
        const double want = (c == 0 ? 1 : -1) * (posed(v, c) - origin(c)) / per_metre;
        worst = std::max(worst, std::abs(x - want));
      }
    }
  }
  // Metres: 1e-6 m is a thousandth of a pixel here.
  EXPECT_LT(worst, 1e-6) << worst;
}

TEST(HeadGltf, TheTextFormCarriesTheSameBuffer) {
  Eigen::MatrixXd points;
  const HeadClip clip = MouthClip(points);
  const Glb g = ParseGlb(Write(clip, true));
  const nlohmann::json text = nlohmann::json::parse(Write(clip, false));
  const std::string uri = text["buffers"][0]["uri"];
  const std::string prefix = "data:application/octet-stream;base64,";
  ASSERT_EQ(uri.substr(0, prefix.size()), prefix);
  const std::string bin = g.bin;
  EXPECT_EQ(uri.substr(prefix.size()),
            Base64Encode(std::span(reinterpret_cast<const std::uint8_t*>(bin.data()), bin.size())));
  EXPECT_EQ(text["meshes"], g.json["meshes"]);
}

TEST(HeadGltf, OneFrameAndBadInput) {
  Eigen::MatrixXd points, one_frame;
  HeadClip one = MouthClip(points);
  one_frame = points.topRows(1);
  one.points = &one_frame;
  one.blendshapes.conservativeResize(1, Eigen::NoChange);
  const Glb g = ParseGlb(Write(one, true));
  EXPECT_EQ(g.json["meshes"][0]["extras"]["targetNames"].size(), 2u);  // no modes from one frame
  Eigen::MatrixXd bad;
  HeadClip nan = MouthClip(bad);
  bad(3, 7) = std::nan("");
  EXPECT_THROW(Write(nan, true), Error);
  Eigen::MatrixXd empty;
  HeadClip none = MouthClip(points);
  empty.resize(0, points.cols());
  none.points = &empty;
  none.blendshapes.resize(0, 2);
  EXPECT_THROW(Write(none, true), Error);
}

}  // namespace
}  // namespace vox::head
