// The controls a Motion carries (ARKit blendshapes, visemes, action units, mouth shapes and
// Rhubarb cues), the formats that write them (.controls.json, .controls.csv, .html, the motion
// JSON's "controls") and voxface/lipsync.hpp, as a library user sees them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include <nlohmann/json.hpp>

#include "api/api_test_util.h"
#include "voxface/lipsync.hpp"
#include "common/shell_util.h"

namespace voxface {
namespace {

// 0.6 s of quiet, 1.2 s of voiced tone, 0.6 s of quiet: speech between two silences.
std::vector<float> Utterance(int rate, int channels) {
  std::vector<float> s = testing::Tone(rate, channels, 2.4);
  const std::size_t quiet = static_cast<std::size_t>(0.6 * rate) * static_cast<std::size_t>(channels);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (i < quiet || i >= s.size() - quiet) s[i] *= 0.01f;
  return s;
}

TEST(ApiControls, EveryFrameHasItsControls) {
  const std::vector<float> audio = Utterance(16000, 1);
  const Motion m = Animator(Model::Default()).Animate(audio.data(), audio.size(), 16000);
  const auto t = static_cast<std::size_t>(m.frames());
  ASSERT_EQ(t, 60u);
  ASSERT_EQ(m.blendshape_names().size(), 52u);
  EXPECT_EQ(m.blendshape_names()[17], "jawOpen");
  const std::vector<double> b = m.blendshapes();
  ASSERT_EQ(b.size(), t * 52);
  for (double v : b) ASSERT_TRUE(v >= 0 && v <= 1);
  ASSERT_EQ(m.viseme_names().size(), 15u);
  const std::vector<double> v = m.visemes();
  for (std::size_t f = 0; f < t; ++f) {
    double sum = 0;
    for (std::size_t k = 0; k < 15; ++k) sum += v[f * 15 + k];
    EXPECT_NEAR(sum, 1, 1e-9) << f;
  }
  EXPECT_EQ(m.action_units().size(), t * m.action_unit_names().size());
  EXPECT_FALSE(m.action_unit_names().empty());
  EXPECT_FALSE(m.undriven_blendshapes().empty());
  const std::string shapes = m.mouth_shapes();
  ASSERT_EQ(shapes.size(), t);
  // The quiet ends are silence (X), the tone is speech.
  EXPECT_EQ(shapes.front(), 'X');
  EXPECT_EQ(shapes.back(), 'X');
  EXPECT_NE(shapes[30], 'X');
  const std::vector<Motion::MouthCue> cues = m.mouth_cues();
  ASSERT_FALSE(cues.empty());
  EXPECT_EQ(cues.front().start, 0);
  for (std::size_t i = 1; i < cues.size(); ++i) EXPECT_EQ(cues[i].start, cues[i - 1].end);
  EXPECT_NEAR(cues.back().end, 2.4, 0.011);
}

TEST(ApiControls, FilesByExtension) {
  const std::vector<float> audio = Utterance(16000, 1);
  const Motion m = Animator(Model::Default()).Animate(audio.data(), audio.size(), 16000);
  const std::filesystem::path dir = testing::Scratch();
  EXPECT_EQ(FindExporter("a.controls.csv")->name(), "controls-csv");
  EXPECT_EQ(FindExporter("a.CONTROLS.JSON")->name(), "controls-json");
  EXPECT_EQ(FindExporter("a.csv")->name(), "csv");
  Export(m, (dir / "c.controls.csv").string());
  // Live Link Face's layout (tests/controls checks the header in full): each shape's column,
  // PascalCase there, holds the motion's blendshape of that name to 6 decimals, every frame.
  std::istringstream csv(vox::testutil::ReadFile(dir / "c.controls.csv"));
  std::string header, row;
  std::getline(csv, header);
  std::vector<std::string> columns;
  for (std::stringstream h(header); std::getline(h, row, ',');) columns.push_back(row);
  ASSERT_EQ(columns.size(), 63u) << header;
  EXPECT_EQ(columns[0], "Timecode");
  EXPECT_EQ(columns[1], "BlendShapeCount");
  const std::vector<std::string>& names = m.blendshape_names();
  const std::vector<double> b = m.blendshapes();
  int rows = 0;
  for (; std::getline(csv, row); ++rows) {
    std::vector<std::string> cells;
    for (std::stringstream r(row); std::getline(r, header, ',');) cells.push_back(header);
    ASSERT_EQ(cells.size(), 63u) << row;
    for (std::size_t k = 2; k < 54; ++k) {
      const std::string name = static_cast<char>(std::tolower(columns[k][0])) + columns[k].substr(1);
      const auto at = static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
      ASSERT_LT(at, names.size()) << columns[k];
      EXPECT_NEAR(std::stod(cells[k]), b[static_cast<std::size_t>(rows) * 52 + at], 5e-7 + 1e-12) << columns[k];
    }
  }
  EXPECT_EQ(rows, m.frames());
  // The motion JSON carries the cues and each frame's mouth shape, as the motion says.
  Export(m, (dir / "c.json").string());
  const nlohmann::json json = nlohmann::json::parse(vox::testutil::ReadFile(dir / "c.json"));
  const std::vector<Motion::MouthCue> cues = m.mouth_cues();
  ASSERT_EQ(json["mouth_cues"].size(), cues.size());
  for (std::size_t i = 0; i < cues.size(); ++i) {
    EXPECT_NEAR(json["mouth_cues"][i]["start"].get<double>(), cues[i].start, 0.005 + 1e-9) << i;
    EXPECT_NEAR(json["mouth_cues"][i]["end"].get<double>(), cues[i].end, 0.005 + 1e-9) << i;
    EXPECT_EQ(json["mouth_cues"][i]["value"], std::string(1, cues[i].shape)) << i;
  }
  ASSERT_EQ(json["frames"].size(), static_cast<std::size_t>(m.frames()));
  const std::string shapes = m.mouth_shapes();
  for (int t = 0; t < m.frames(); ++t)
    EXPECT_EQ(json["frames"][static_cast<std::size_t>(t)]["controls"]["mouth_shape"],
              std::string(1, shapes[static_cast<std::size_t>(t)])) << t;
}

TEST(ApiControls, PlayerPageCarriesTheInputsOwnAudio) {
  const std::filesystem::path dir = testing::Scratch();
  const std::filesystem::path wav = dir / "stereo44.wav";
  testing::WriteFloatWav(wav, Utterance(44100, 2), 44100, 2);
  const Model model = Model::Default();
  const Motion m = Animator(model).AnimateFile(wav.string());
  const std::filesystem::path page = dir / "p.html";
  Export(m, page.string(), ExportContext{&model, wav.string()});
  const std::string html = vox::testutil::ReadFile(page);
  // A WAV goes in as it is: its base64 is the file's, so rate and channels are the input's.
  const std::size_t bytes = std::filesystem::file_size(wav);
  const std::size_t at = html.find("\"audio\":{\"mime\":\"audio/wav\",\"base64\":\"");
  ASSERT_NE(at, std::string::npos);
  const std::size_t start = html.find("\"base64\":\"", at) + 10;
  const std::size_t end = html.find('"', start);
  EXPECT_EQ(end - start, (bytes + 2) / 3 * 4);
  EXPECT_EQ(html.substr(start, 4), "UklG");
  // The page needs the model's reference face.
  EXPECT_THROW(Export(m, (dir / "q.html").string()), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "q.html"));
}

TEST(ApiLipsync, RhubarbFormatsAndOptions) {
  const std::vector<float> audio = Utterance(16000, 1);
  const Motion m = Animator(Model::Default()).Animate(audio.data(), audio.size(), 16000);
  std::ostringstream tsv;
  WriteLipsync(m, "speech.wav", {}, tsv);
  std::istringstream lines(tsv.str());
  std::string line, last;
  int n = 0;
  while (std::getline(lines, line)) {
    last = line;
    ++n;
  }
  EXPECT_EQ(n, static_cast<int>(m.mouth_cues().size()) + 1);
  EXPECT_EQ(last, "2.40\tX");  // Rhubarb's closing line: the end time, mouth at rest
  LipsyncOptions basic;
  basic.extended_shapes = "";
  for (const Motion::MouthCue& c : LipsyncCues(m, basic)) EXPECT_TRUE(c.shape >= 'A' && c.shape <= 'F') << c.shape;
  LipsyncOptions bad;
  bad.extended_shapes = "Q";
  EXPECT_THROW(CheckLipsyncOptions(bad), Error);
  bad = {};
  bad.format = "srt";
  EXPECT_THROW(CheckLipsyncOptions(bad), Error);
  bad = {};
  bad.format = "dat";
  bad.dat_frame_rate = 12;
  EXPECT_THROW(CheckLipsyncOptions(bad), Error);
  std::ostringstream events_out;
  {
    LipsyncEvents events(events_out);
    events.Start("speech.wav");
    events.Progress(0.5);
    events.Success();
  }
  // Rhubarb's machine-readable events, one JSON object a line: the start naming the file, the
  // progress as a fraction, the success.
  std::istringstream event_lines(events_out.str());
  std::vector<nlohmann::json> events;
  for (std::string e; std::getline(event_lines, e);) events.push_back(nlohmann::json::parse(e));
  ASSERT_GE(events.size(), 3u) << events_out.str();
  EXPECT_EQ(events.front()["type"], "start");
  EXPECT_EQ(events.front()["file"], "speech.wav");
  EXPECT_EQ(events.back()["type"], "success");
  const auto progress = std::find_if(events.begin(), events.end(), [](const auto& e) { return e["type"] == "progress"; });
  ASSERT_NE(progress, events.end()) << events_out.str();
  EXPECT_EQ((*progress)["value"], 0.5);
}

}  // namespace
}  // namespace voxface

namespace voxface {
namespace {

// Speech against silence, judged by GRID's word alignments (which the model never saw as
// labels): a frame is speech when its centre lies inside a word other than sil / sp.
TEST(ApiControlsShared, VoicingAgreesWithTheAlignFiles) {
  const std::filesystem::path grid = std::filesystem::path(VOX_SHARED_DIR) / "data/grid-s1";
  if (!std::filesystem::exists(grid / "align")) GTEST_SKIP() << "../shared not present";
  std::vector<std::filesystem::path> videos;
  for (const auto& e : std::filesystem::directory_iterator(grid / "video")) videos.push_back(e.path());
  std::sort(videos.begin(), videos.end());
  const Animator animator(Model::Default());
  double sum = 0, worst = 1;
  int clips = 0;
  for (std::size_t i = 0; i < videos.size(); i += 5) {
    const Motion m = animator.AnimateFile(videos[i].string());
    std::vector<int> truth(static_cast<std::size_t>(m.frames()), 0);
    std::ifstream align(grid / "align" / (videos[i].stem().string() + ".align"));
    long a, b;
    std::string word;
    while (align >> a >> b >> word)
      if (word != "sil" && word != "sp")
        for (int t = 0; t < m.frames(); ++t)
          if (a / 25000.0 <= (t + 0.5) / 25 && (t + 0.5) / 25 < b / 25000.0) truth[static_cast<std::size_t>(t)] = 1;
    const std::vector<double> v = m.voicing();
    int agree = 0;
    for (int t = 0; t < m.frames(); ++t) agree += (v[static_cast<std::size_t>(t)] >= 0.5) == (truth[static_cast<std::size_t>(t)] == 1);
    const double acc = static_cast<double>(agree) / m.frames();
    sum += acc;
    worst = std::min(worst, acc);
    ++clips;
  }
  ASSERT_EQ(clips, 20);
  // Measured: mean 0.940, worst 0.800 (session 6); with the breath gate (sound with no voice
  // near it is silence, issue 23) mean 0.957, worst 0.920 (session 14).
  EXPECT_GE(sum / clips, 0.94);
  EXPECT_GE(worst, 0.88);
  std::printf("voicing vs align: mean %.3f, worst %.3f over %d clips\n", sum / clips, worst, clips);
}

}  // namespace
}  // namespace voxface
