// The exporter registry (by name, by extension, case-insensitive, the unknown-format error) and
// the log callback.
#include <gtest/gtest.h>

#include <algorithm>

#include <fstream>
#include <iterator>
#include <mutex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "api/api_test_util.h"
#include "common/shell_util.h"

namespace voxface {
namespace {

Motion ShortMotion() {
  const std::vector<float> audio = testing::Tone(16000, 1, 0.4);
  return Animator(Model::Default()).Animate(audio.data(), audio.size(), 16000);
}

TEST(ApiExport, FindByNameOrExtensionIgnoringCase) {
  EXPECT_EQ(FindExporter("json")->name(), "json");
  EXPECT_EQ(FindExporter("CSV")->name(), "csv");
  EXPECT_EQ(FindExporter("out/speech.Json")->name(), "json");
  EXPECT_EQ(FindExporter("/tmp/a.b/SPEECH.CSV")->name(), "csv");
  const std::vector<std::string> names = ExporterNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "json"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "csv"), names.end());
}

TEST(ApiExport, UnknownExtensionListsTheKnownOnes) {
  try {
    FindExporter("speech.xyz");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("speech.xyz"), std::string::npos) << what;
    EXPECT_NE(what.find(".json"), std::string::npos) << what;
    EXPECT_NE(what.find(".csv"), std::string::npos) << what;
  }
  EXPECT_THROW(FindExporter("no_extension"), Error);
}

TEST(ApiExport, WritesJsonAndCsvByExtension) {
  const Motion m = ShortMotion();
  const auto json = testing::Scratch() / "motion.JSON";
  const auto csv = testing::Scratch() / "motion.csv";
  Export(m, json.string());
  Export(m, csv.string());
  const std::string j = vox::testutil::ReadFile(json), c = vox::testutil::ReadFile(csv);
  // Both files read back as their layouts say (docs/api.md), every number the motion's own to the
  // printed precision: points 3 decimals, times 6, confidences 6 significant digits.
  const nlohmann::json doc = nlohmann::json::parse(j);
  EXPECT_EQ(doc["fps"].get<double>(), 25.0);
  EXPECT_EQ(doc["point_names"].get<std::vector<std::string>>(), m.point_names());
  ASSERT_EQ(doc["frames"].size(), static_cast<std::size_t>(m.frames()));
  for (int t = 0; t < m.frames(); ++t) {
    const nlohmann::json& f = doc["frames"][static_cast<std::size_t>(t)];
    EXPECT_EQ(f["frame"].get<int>(), t);
    EXPECT_NEAR(f["time"].get<double>(), m.time(t), 5e-7);
    EXPECT_EQ(f["state"].get<int>(), m.state(t));
    EXPECT_NEAR(f["confidence"].get<double>(), m.confidence(t), 5e-6 * m.confidence(t) + 1e-12);
    ASSERT_EQ(f["points"].size(), static_cast<std::size_t>(m.point_count()));
    for (int p = 0; p < m.point_count(); ++p) {
      const nlohmann::json& xy = f["points"][m.point_names()[static_cast<std::size_t>(p)]];
      EXPECT_NEAR(xy[0].get<double>(), m.x(t, p), 5e-4 + 1e-9);
      EXPECT_NEAR(xy[1].get<double>(), m.y(t, p), 5e-4 + 1e-9);
    }
  }
  std::istringstream rows(c);
  std::string line;
  ASSERT_TRUE(std::getline(rows, line));
  std::string header = "frame,time,state,confidence";
  for (const std::string& n : m.point_names()) header += "," + n + "_x," + n + "_y";
  EXPECT_EQ(line, header);
  for (int t = 0; t < m.frames(); ++t) {
    ASSERT_TRUE(std::getline(rows, line)) << "row " << t;
    std::vector<double> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
    ASSERT_EQ(cells.size(), 4u + 2u * static_cast<std::size_t>(m.point_count())) << line;
    EXPECT_EQ(cells[0], t);
    EXPECT_NEAR(cells[1], m.time(t), 5e-7);
    EXPECT_EQ(cells[2], m.state(t));
    EXPECT_NEAR(cells[3], m.confidence(t), 5e-6 * m.confidence(t) + 1e-12);
    for (int p = 0; p < m.point_count(); ++p) {
      EXPECT_NEAR(cells[4 + 2 * static_cast<std::size_t>(p)], m.x(t, p), 5e-4 + 1e-9);
      EXPECT_NEAR(cells[5 + 2 * static_cast<std::size_t>(p)], m.y(t, p), 5e-4 + 1e-9);
    }
  }
  EXPECT_FALSE(std::getline(rows, line)) << "a row past the frames: " << line;
  // An explicit format wins over the extension.
  const auto forced = testing::Scratch() / "motion.txt";
  Export(m, forced.string(), {}, "json");
  EXPECT_EQ(vox::testutil::ReadFile(forced), j);
  EXPECT_THROW(Export(m, (testing::Scratch() / "motion.xyz").string()), Error);
}

// A format a caller adds: found by its extension, replacing none of the built-in ones.
class CountingExporter final : public Exporter {
 public:
  std::string name() const override { return "count"; }
  std::vector<std::string> extensions() const override { return {".frames"}; }
  void Write(const Motion& motion, const ExportContext&, const std::string& path) const override {
    std::ofstream(path) << motion.frames() << "\n";
  }
};

TEST(ApiExport, RegisteredFormatIsFoundByExtension) {
  RegisterExporter(std::make_shared<CountingExporter>());
  const Motion m = ShortMotion();
  const auto path = testing::Scratch() / "motion.FRAMES";
  Export(m, path.string());
  EXPECT_EQ(vox::testutil::ReadFile(path), std::to_string(m.frames()) + "\n");
  EXPECT_EQ(FindExporter("json")->name(), "json");
  EXPECT_THROW(RegisterExporter(nullptr), Error);
}

// What the runtime logs on a damaged file: FFmpeg's decoder errors and our count of skipped
// packets, reported once when the file is closed. The damaged file is an AAC stream with bytes overwritten.
TEST(ApiLog, CallbackReceivesTheDecodersMessage) {
  if (!vox::testutil::HaveFfmpeg()) GTEST_SKIP() << "ffmpeg CLI not installed";
  const auto aac = testing::Scratch() / "damaged.aac";
  const auto [rc, out] = vox::testutil::Shell(
      "ffmpeg -v error -y -f lavfi -i sine=frequency=220:duration=1 -ar 16000 -c:a aac '" + aac.string() + "'");
  ASSERT_EQ(rc, 0) << out;
  {
    std::fstream f(aac, std::ios::in | std::ios::out | std::ios::binary);
    // Inverted bytes every 500: the AAC decoder rejects those packets and goes on (see
    // tests/capi/capi_test.c).
    for (int off = 2000; off < 6000; off += 500) {
      f.seekg(off);
      const int c = f.get();
      f.seekp(off);
      f.put(static_cast<char>(c ^ 0xff));
    }
  }
  std::mutex mutex;
  std::vector<std::pair<LogLevel, std::string>> messages;
  SetLogCallback([&](LogLevel level, const std::string& message) {
    const std::lock_guard lock(mutex);
    messages.emplace_back(level, message);
  });
  const Motion m = Animator(Model::Default()).AnimateFile(aac.string());
  SetLogCallback({});
  EXPECT_GT(m.frames(), 0);
  ASSERT_FALSE(messages.empty());
  // Ours, once, when the file is closed...
  EXPECT_EQ(messages.back().first, LogLevel::kInfo);
  EXPECT_NE(messages.back().second.find(aac.string() + ": skipped"), std::string::npos) << messages.back().second;
  // ... and FFmpeg's own lines ("[aac @ 0x...] ..."), through the callback instead of stderr.
  EXPECT_TRUE(std::any_of(messages.begin(), messages.end(), [](const auto& m) {
    return m.second.find(" @ ") != std::string::npos && m.second.back() != '\n';
  }));
  // Quiet: the message is not produced at all.
  messages.clear();
  SetLogLevel(LogLevel::kQuiet);
  SetLogCallback([&](LogLevel, const std::string& message) { messages.emplace_back(LogLevel::kInfo, message); });
  Animator(Model::Default()).AnimateFile(aac.string());
  SetLogCallback({});
  SetLogLevel(LogLevel::kInfo);
  EXPECT_TRUE(messages.empty());
}

// 60 s of tone bursts (1500 frames: past one block of the offline window, so AnimateFileTo
// writes two blocks) as a float WAV.
std::string BurstsFile() {
  std::vector<float> audio = testing::Tone(16000, 1, 60);
  for (std::size_t i = 0; i < audio.size(); ++i)
    if ((i / 24000) % 3 == 2) audio[i] *= 0.001f;  // 1 s on, 0.5 s near silence
  const auto path = testing::Scratch() / "bursts.wav";
  testing::WriteFloatWav(path, audio, 16000, 1);
  return path.string();
}

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

TEST(ApiExport, AnimateFileToWritesExportsBytesBlockByBlock) {
  const std::string audio = BurstsFile();
  const Model model = Model::Default();
  const Animator animator(model);
  const Motion motion = animator.AnimateFile(audio);
  ASSERT_GT(motion.frames(), 1250);
  const std::vector<std::string> names = {"m.json", "m.csv", "m.controls.json", "m.controls.csv", "m.visemes.csv",
                                          "m.tsv",  "m.xml", "m.rhubarb.json",  "m.dat"};
  const ExportContext context{&model, audio};
  std::vector<ExportOutput> outputs;
  for (const std::string& n : names) outputs.push_back({(testing::Scratch() / ("blocks." + n)).string(), nullptr, context});
  animator.AnimateFileTo(audio, outputs);
  for (const std::string& n : names) {
    const auto whole = testing::Scratch() / ("whole." + n);
    Export(motion, whole.string(), context);
    const std::string a = Slurp(whole), b = Slurp(testing::Scratch() / ("blocks." + n));
    EXPECT_FALSE(a.empty()) << n;
    EXPECT_TRUE(a == b) << n << ": " << a.size() << " vs " << b.size() << " bytes";
  }
  // With a format that needs the whole motion among them, it is made whole first: the same files.
  const auto page = testing::Scratch() / "mixed.html", json = testing::Scratch() / "mixed.json";
  animator.AnimateFileTo(audio, {{page.string(), nullptr, context}, {json.string(), nullptr, context}});
  EXPECT_TRUE(Slurp(json) == Slurp(testing::Scratch() / "whole.m.json"));
  EXPECT_GT(std::filesystem::file_size(page), 0u);
}

TEST(ApiExport, AnimateFileToLeavesNoFileWhenTheInputFails) {
  const Animator animator(Model::Default());
  const auto out = testing::Scratch() / "never.json";
  const std::string message = testing::ErrorOf([&] { animator.AnimateFileTo("/nonexistent/in.wav", {{out.string(), nullptr, {}}}); });
  EXPECT_NE(message.find("/nonexistent/in.wav"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace voxface
