// The 3D head through the real CLI (issue 13): .glb / .gltf and `--view 3d` MP4s are written,
// and a model without a reference image, a model whose points cannot carry a head (collinear),
// an unwritable output and a turn without the 3D view fail with one line naming the output,
// leaving no file and no temporary behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/shell_util.h"
#include "common/wav_util.h"
#include "model/voxface_model.h"

namespace vox {
namespace {

namespace fs = std::filesystem;

// Quiet: only errors reach the output the tests read.
std::pair<int, std::string> QuietCli(const std::string& args) { return testutil::Cli("-q " + args); }
fs::path Dir() { return testutil::ScratchDir("voxface_head3d_cli"); }

// 1.2 s of a vowel-like buzz with a pause, 16-bit mono; each test its own copy (CTest -j).
fs::path Wav() {
  const fs::path path = Dir() / testutil::ThisTestsFile("buzz.wav");
  const int n = 19200;
  std::vector<int16_t> s(n);
  for (int i = 0; i < n; ++i) {
    const double on = (i / 4000) % 2 == 0 ? 1.0 : 0.0;
    s[static_cast<std::size_t>(i)] = static_cast<int16_t>(on * 6000 * std::sin(i * 0.05) * std::sin(i * 0.0031));
  }
  return testutil::WriteWav(path, s);
}

// The default model changed by `edit`, saved under `name`.
template <typename Edit>
fs::path EditedModel(const std::string& name, Edit edit) {
  model::VoxfaceModel m = model::LoadModel(VOX_SOURCE_DIR "/models/default.vxf");
  edit(m);
  const fs::path path = Dir() / name;
  model::SaveModel(m, path);
  return path;
}

// Nothing named `out` or `out.tmp-*` is left.
bool NothingLeft(const fs::path& out) {
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    if (e.path().filename().string().rfind(out.filename().string(), 0) == 0) return false;
  return true;
}

// A .glb read back by its container's layout (glTF 2.0 §4.4): the 12-byte header (magic,
// version 2, the file's length), a JSON chunk, then the BIN chunk.
struct Head3dGlb {
  nlohmann::json json;
  std::string bin;
};

Head3dGlb ReadHead3dGlb(const std::string& bytes) {
  const auto u32 = [&](std::size_t at) {
    uint32_t v = 0;
    if (at + 4 <= bytes.size()) std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  EXPECT_EQ(u32(4), 2u);
  EXPECT_EQ(u32(8), bytes.size());
  EXPECT_EQ(bytes.substr(16, 4), "JSON");
  const std::size_t bin_at = 20 + u32(12);
  EXPECT_EQ(bytes.substr(bin_at + 4, 4), std::string("BIN\0", 4));
  EXPECT_EQ(bin_at + 8 + u32(bin_at), bytes.size());
  return {nlohmann::json::parse(bytes.substr(20, u32(12))), bytes.substr(bin_at + 8, u32(bin_at))};
}

// RFC 4648 base64, for the .gltf's data URI.
std::string DecodeHead3dBase64(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  uint32_t bits = 0;
  int have = 0;
  for (const char c : text) {
    if (c == '=') break;
    bits = bits << 6 | static_cast<uint32_t>(alphabet.find(c));
    if ((have += 6) >= 8) out += static_cast<char>(bits >> (have -= 8) & 0xff);
  }
  return out;
}

TEST(Head3dCli, WritesGlbGltfAndA3dVideo) {
  const fs::path wav = Wav();
  const fs::path glb = Dir() / testutil::ThisTestsFile("head.glb"), gltf = Dir() / testutil::ThisTestsFile("head.gltf");
  for (const fs::path& out : {glb, gltf}) {
    fs::remove(out);
    const auto [rc, text] = QuietCli("animate " + wav.string() + " -o " + out.string());
    ASSERT_EQ(rc, 0) << text;
  }
  // The binary form: one animation with a key per frame of the 1.2 s input (30 at 25 fps, 0 to
  // 1.16 s), its weights one per morph target, and the model's reference face as the PNG texture.
  const Head3dGlb g = ReadHead3dGlb(testutil::ReadFile(glb));
  EXPECT_EQ(g.json["asset"]["version"], "2.0");
  ASSERT_EQ(g.json["buffers"].size(), 1u);
  EXPECT_EQ(g.json["buffers"][0]["byteLength"].get<std::size_t>(), g.bin.size());
  const auto& accessors = g.json["accessors"];
  const auto& sampler = g.json["animations"][0]["samplers"][0];
  const auto& times = accessors[sampler["input"].get<std::size_t>()];
  EXPECT_EQ(times["count"], 30);
  EXPECT_NEAR(times["min"][0].get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(times["max"][0].get<double>(), 29 / 25.0, 1e-6);
  const auto& prim = g.json["meshes"][0]["primitives"][0];
  EXPECT_EQ(accessors[sampler["output"].get<std::size_t>()]["count"].get<std::size_t>(), 30 * prim["targets"].size());
  const auto& view = g.json["bufferViews"][g.json["images"][0]["bufferView"].get<std::size_t>()];
  const std::string png = g.bin.substr(view.value("byteOffset", std::size_t{0}), view["byteLength"].get<std::size_t>());
  const model::VoxfaceModel m = model::LoadModel(VOX_SOURCE_DIR "/models/default.vxf");
  EXPECT_TRUE(png == std::string(m.reference_png.begin(), m.reference_png.end())) << "the texture is not the model's face";
  // The text form: the same document, its buffer the same bytes as a data URI.
  const nlohmann::json doc = nlohmann::json::parse(testutil::ReadFile(gltf));
  const std::string uri = doc["buffers"][0]["uri"], prefix = "data:application/octet-stream;base64,";
  ASSERT_EQ(uri.rfind(prefix, 0), 0u);
  EXPECT_TRUE(DecodeHead3dBase64(uri.substr(prefix.size())) == g.bin);
  for (const char* key : {"meshes", "accessors", "bufferViews", "animations", "nodes", "images"})
    EXPECT_EQ(doc[key], g.json[key]) << key;
  if (!testutil::HaveFfmpeg()) GTEST_SKIP() << "ffmpeg not installed: the MP4's frames are not counted";
  const fs::path mp4 = Dir() / testutil::ThisTestsFile("head3d.mp4");
  fs::remove(mp4);
  const auto [rc, text] = QuietCli("animate " + wav.string() + " --view 3d --yaw 20 -o " + mp4.string());
  ASSERT_EQ(rc, 0) << text;
  const auto [prc, frames] = testutil::Shell("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                             "stream=nb_read_frames -of csv=p=0 " + mp4.string());
  EXPECT_EQ(std::stoi(frames), 30) << frames;  // 1.2 s at 25 fps
}

TEST(Head3dCli, AModelWithoutAReferenceImageFailsNamingTheOutput) {
  const fs::path wav = Wav();
  const fs::path model = EditedModel("no-image.vxf", [](model::VoxfaceModel& m) {
    m.reference_png.clear();
    m.reference_points.resize(0, 2);
  });
  for (const std::string& out_args : {std::string("-o ") + (Dir() / "a.glb").string(),
                                      std::string("--view 3d -o ") + (Dir() / "a.mp4").string()}) {
    const fs::path out = out_args.substr(out_args.rfind(' ') + 1);
    const auto [rc, text] = QuietCli("animate " + wav.string() + " --model " + model.string() + " " + out_args);
    EXPECT_EQ(rc, 1) << text;
    EXPECT_EQ(testutil::CountLines(text), 1) << text;
    EXPECT_NE(text.find(out.string() + ": "), std::string::npos) << text;
    EXPECT_NE(text.find("no reference face image"), std::string::npos) << text;
    EXPECT_TRUE(NothingLeft(out)) << out;
  }
}

TEST(Head3dCli, CollinearPointsAreADegenerateFit) {
  const fs::path wav = Wav();
  const fs::path model = EditedModel("collinear.vxf", [](model::VoxfaceModel& m) {
    for (Eigen::Index i = 0; i < m.reference_points.rows(); ++i)
      m.reference_points(i, 1) = 60 + 0.4 * m.reference_points(i, 0);
  });
  for (const std::string& out_args : {std::string("-o ") + (Dir() / "d.glb").string(),
                                      std::string("--view 3d -o ") + (Dir() / "d.mp4").string()}) {
    const fs::path out = out_args.substr(out_args.rfind(' ') + 1);
    const auto [rc, text] = QuietCli("animate " + wav.string() + " --model " + model.string() + " " + out_args);
    EXPECT_EQ(rc, 1) << text;
    EXPECT_EQ(testutil::CountLines(text), 1) << text;
    EXPECT_NE(text.find(out.string()), std::string::npos) << text;
    EXPECT_NE(text.find("degenerate"), std::string::npos) << text;
    EXPECT_TRUE(NothingLeft(out)) << out;
  }
}

TEST(Head3dCli, UnwritableOutputsAndTurnsWithoutTheView) {
  const fs::path wav = Wav();
  // /sys takes no new files, even from root.
  const auto [rc, text] = QuietCli("animate " + wav.string() + " -o /sys/voxface-head.glb");
  EXPECT_EQ(rc, 1) << text;
  EXPECT_EQ(testutil::CountLines(text), 1) << text;
  EXPECT_NE(text.find("/sys/voxface-head.glb: cannot open for writing"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists("/sys/voxface-head.glb"));
  for (const std::string& bad : {std::string("--yaw 10"), std::string("--view 3d --yaw 90"), std::string("--view 4d")}) {
    const auto [urc, utext] = QuietCli("animate " + wav.string() + " " + bad + " -o " + (Dir() / "u.mp4").string());
    EXPECT_EQ(urc, 2) << bad << ": " << utext;
    EXPECT_EQ(testutil::CountLines(utext), 1) << utext;
    EXPECT_TRUE(NothingLeft(Dir() / "u.mp4"));
  }
}

}  // namespace
}  // namespace vox
