// The exporter registry (by name, by extension, case-insensitive, the unknown-format error) and
// the log callback.
#include <gtest/gtest.h>

#include <algorithm>

#include <fstream>
#include <iterator>
#include <mutex>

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
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j.front(), '{');
  EXPECT_NE(j.find(m.point_names().front()), std::string::npos);
  // One header line plus one row per frame.
  EXPECT_EQ(std::count(c.begin(), c.end(), '\n'), m.frames() + 1);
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

}  // namespace
}  // namespace voxface
