// The 3D head through the real CLI (issue 13): .glb / .gltf and `--view 3d` MP4s are written,
// and a model without a reference image, a model whose points cannot carry a head (collinear),
// an unwritable output and a turn without the 3D view fail with one line naming the output,
// leaving no file and no temporary behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "common/shell_util.h"
#include "model/voxface_model.h"

namespace vox {
namespace {

namespace fs = std::filesystem;

// Quiet: only errors reach the output the tests read.
std::pair<int, std::string> QuietCli(const std::string& args) { return testutil::Cli("-q " + args); }
fs::path Dir() { return testutil::ScratchDir("voxface_head3d_cli"); }

// 1.2 s of a vowel-like buzz with a pause, 16-bit mono.
fs::path Wav() {
  const fs::path path = Dir() / "buzz.wav";
  const int rate = 16000, n = 19200;
  std::ofstream f(path, std::ios::binary);
  auto u32 = [&](uint32_t v) { f.write(reinterpret_cast<const char*>(&v), 4); };
  auto u16 = [&](uint16_t v) { f.write(reinterpret_cast<const char*>(&v), 2); };
  f.write("RIFF", 4), u32(36 + 2 * n), f.write("WAVEfmt ", 8), u32(16), u16(1), u16(1), u32(rate), u32(2 * rate);
  u16(2), u16(16), f.write("data", 4), u32(2 * n);
  for (int i = 0; i < n; ++i) {
    const double on = (i / 4000) % 2 == 0 ? 1.0 : 0.0;
    u16(static_cast<uint16_t>(static_cast<int16_t>(on * 6000 * std::sin(i * 0.05) * std::sin(i * 0.0031))));
  }
  return path;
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

TEST(Head3dCli, WritesGlbGltfAndA3dVideo) {
  const fs::path wav = Wav();
  for (const std::string ext : {".glb", ".gltf"}) {
    const fs::path out = Dir() / ("head" + ext);
    fs::remove(out);
    const auto [rc, text] = QuietCli("animate " + wav.string() + " -o " + out.string());
    ASSERT_EQ(rc, 0) << text;
    std::ifstream f(out, std::ios::binary);
    std::string head(4, '\0');
    f.read(head.data(), 4);
    EXPECT_EQ(head, ext == ".glb" ? "glTF" : "{\n \"");
  }
  if (!testutil::HaveFfmpeg()) GTEST_SKIP() << "ffmpeg not installed: the MP4's frames are not counted";
  const fs::path mp4 = Dir() / "head3d.mp4";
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
