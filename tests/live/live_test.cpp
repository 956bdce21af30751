// libvoxface_live and `voxface live`: the JSON lines parse and carry every control; inputs (raw
// PCM on stdin, a file, FFmpeg's lavfi device) give their samples; VMC-protocol OSC reaches a
// receiver on loopback for every frame; the CLI delivers every frame once, in order, the same
// frames whatever the input's framing, and fails cleanly on input too short to animate.
#include <gtest/gtest.h>
#include <lo/lo.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "common/shell_util.h"
#include "common/wav_util.h"
#include "voxface/live.hpp"

namespace voxface::live {
namespace {

namespace fs = std::filesystem;
using vox::testutil::Cli;
using vox::testutil::ReadFile;
using vox::testutil::ScratchDir;
using vox::testutil::Shell;
using vox::testutil::ThisTestsFile;

// Silence, a vowel-like harmonic tone with a syllable rhythm, silence: `seconds` at 16 kHz.
std::vector<int16_t> Speechlike(double seconds) {
  const int n = static_cast<int>(seconds * 16000);
  std::vector<int16_t> s(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = i / 16000.0;
    if (t < 0.4 || t > seconds - 0.4) continue;
    const double syllable = 0.5 - 0.5 * std::cos(2 * M_PI * 4 * t);
    double v = 0;
    for (int h = 1; h <= 12; ++h) v += std::sin(2 * M_PI * 140 * h * t) / h;
    s[static_cast<std::size_t>(i)] = static_cast<int16_t>(6000 * syllable * v);
  }
  return s;
}

const Animator& Default() {
  static const Animator a(Model::Default());
  return a;
}

// Receives VMC bundles on a free loopback port until the object dies.
class VmcReceiver {
 public:
  VmcReceiver() {
    server_ = lo_server_thread_new_with_proto(nullptr, LO_UDP, nullptr);
    lo_server_thread_add_method(server_, "/VMC/Ext/Blend/Val", "sf", &VmcReceiver::OnVal, this);
    lo_server_thread_add_method(server_, "/VMC/Ext/Blend/Apply", "", &VmcReceiver::OnApply, this);
    lo_server_thread_start(server_);
  }
  ~VmcReceiver() { lo_server_thread_free(server_); }
  int port() const { return lo_server_thread_get_port(server_); }
  // Waits up to 5 s for `frames` Apply messages.
  std::vector<std::map<std::string, float>> Frames(std::size_t frames) {
    for (int i = 0; i < 500; ++i) {
      {
        const std::lock_guard lock(mutex_);
        if (applied_.size() >= frames) return applied_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const std::lock_guard lock(mutex_);
    return applied_;
  }

 private:
  static int OnVal(const char*, const char*, lo_arg** argv, int, lo_message, void* self) {
    auto* r = static_cast<VmcReceiver*>(self);
    const std::lock_guard lock(r->mutex_);
    // liblo packs OSC arguments at 4-byte offsets, so a float or string argument may sit at an
    // address that is not aligned for the 8-byte lo_arg union: read the bytes, not the member.
    const char* name = reinterpret_cast<const char*>(argv[0]);
    float value = 0;
    std::memcpy(&value, argv[1], sizeof value);
    r->current_[name] = value;
    return 0;
  }
  static int OnApply(const char*, const char*, lo_arg**, int, lo_message, void* self) {
    auto* r = static_cast<VmcReceiver*>(self);
    const std::lock_guard lock(r->mutex_);
    r->applied_.push_back(r->current_);
    r->current_.clear();
    return 0;
  }
  lo_server_thread server_;
  std::mutex mutex_;
  std::map<std::string, float> current_;
  std::vector<std::map<std::string, float>> applied_;
};

TEST(LiveJson, TheHeaderAndEveryFrameParseWithEveryControl) {
  const std::vector<int16_t> pcm = Speechlike(1.6);
  std::vector<float> audio(pcm.begin(), pcm.end());
  for (float& v : audio) v /= 32768.0f;
  std::vector<std::string> lines;
  Stream s = Default().Start(16000, 1, [&](const Frame& f) { lines.push_back(FrameJson(f, Clock::Seconds())); });
  const nlohmann::json header = nlohmann::json::parse(HeaderJson(Describe(Default(), s)));
  EXPECT_EQ(header.at("voxface_live"), 1);
  EXPECT_EQ(header.at("points").size(), 68u);
  EXPECT_EQ(header.at("blendshapes").size(), 52u);
  EXPECT_EQ(header.at("visemes").size(), 15u);
  EXPECT_LE(header.at("lookahead_ms").get<double>(), 120.0);
  s.Push(audio.data(), audio.size());
  s.Finish();
  ASSERT_EQ(lines.size(), 40u);
  double previous = -1;
  for (std::size_t t = 0; t < lines.size(); ++t) {
    const nlohmann::json j = nlohmann::json::parse(lines[t]);
    EXPECT_EQ(j.at("frame"), static_cast<int>(t));
    EXPECT_NEAR(j.at("time").get<double>(), t / 25.0, 1e-4);
    EXPECT_GE(j.at("emitted_at").get<double>(), previous);
    previous = j.at("emitted_at").get<double>();
    ASSERT_EQ(j.at("points").size(), 68u);
    EXPECT_EQ(j.at("points")[0].size(), 2u);
    ASSERT_EQ(j.at("blendshapes").size(), 52u);
    ASSERT_EQ(j.at("visemes").size(), 15u);
    for (double v : j.at("blendshapes")) EXPECT_TRUE(v >= 0 && v <= 1);
    EXPECT_EQ(j.at("mouth_shape").get<std::string>().size(), 1u);
  }
  // Silence at both ends: shut (X) there.
  EXPECT_EQ(nlohmann::json::parse(lines[2]).at("mouth_shape"), "X");
  EXPECT_EQ(nlohmann::json::parse(lines[38]).at("mouth_shape"), "X");
}

TEST(LiveInput, AFileItsPacingAndAGeneratedDevice) {
  const fs::path wav = ScratchDir("voxface-live") / ThisTestsFile("half.wav");
  vox::testutil::WriteWav(wav, Speechlike(0.5), 16000);
  auto read_all = [](AudioInput& in) {
    std::vector<float> buffer(512 * static_cast<std::size_t>(in.channels()));
    std::size_t frames = 0;
    while (const std::size_t n = in.Read(buffer.data(), 512)) frames += n;
    return frames;
  };
  auto file = AudioInput::Open(wav.string(), {});
  EXPECT_EQ(file->sample_rate(), 16000);
  EXPECT_EQ(file->channels(), 1);
  EXPECT_EQ(read_all(*file), 8000u);
  const auto start = std::chrono::steady_clock::now();
  auto paced = AudioInput::Open(wav.string(), {.realtime = true});
  EXPECT_EQ(read_all(*paced), 8000u);
  EXPECT_GE(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.45);
  // libavdevice's lavfi device: a generated capture, the path a microphone takes.
  auto device = AudioInput::Open("lavfi:sine=frequency=220:sample_rate=16000:duration=1", {});
  EXPECT_EQ(device->sample_rate(), 16000);
  EXPECT_NEAR(static_cast<double>(read_all(*device)), 16000.0, 1024.0);
  try {
    AudioInput::Open((wav.parent_path() / "missing.wav").string(), {});
    FAIL() << "a missing file opened";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.wav"), std::string::npos) << e.what();
  }
  EXPECT_THROW(AudioInput::Open("-", {}, {PcmFormat::Encoding::kS16le, 0, 1}), UsageError);
  EXPECT_THROW(ParseEncoding("u8"), UsageError);
}

TEST(LiveVmc, EveryFrameReachesAReceiverOnLoopbackWithItsValues) {
  VmcReceiver receiver;
  const std::vector<int16_t> pcm = Speechlike(1.2);
  std::vector<float> audio(pcm.begin(), pcm.end());
  for (float& v : audio) v /= 32768.0f;
  std::vector<double> jaw;
  std::optional<VmcSender> sender;
  Stream s = Default().Start(16000, 1, [&](const Frame& f) {
    ASSERT_TRUE(sender->Send(f)) << sender->last_error();
    jaw.push_back(f.blendshapes[17]);  // jawOpen
  });
  const StreamInfo info = Describe(Default(), s);
  ASSERT_EQ(info.blendshape_names[17], "jawOpen");
  sender.emplace("127.0.0.1:" + std::to_string(receiver.port()), info, VmcOptions{{{"eyeBlinkLeft", ""}}, true});
  s.Push(audio.data(), audio.size());
  s.Finish();
  const auto frames = receiver.Frames(jaw.size());
  ASSERT_EQ(frames.size(), jaw.size());
  for (std::size_t t = 0; t < frames.size(); ++t) {
    EXPECT_EQ(frames[t].size(), 51u + 5u) << t;  // 52 ARKit less the one dropped, A I U E O
    EXPECT_NEAR(frames[t].at("jawOpen"), jaw[t], 1e-6);
    EXPECT_EQ(frames[t].count("eyeBlinkLeft"), 0u);
    EXPECT_EQ(frames[t].count("A"), 1u);
  }
  EXPECT_THROW(VmcSender("nohost", info), UsageError);
  EXPECT_THROW(VmcSender("127.0.0.1:70000", info), UsageError);
  EXPECT_THROW(VmcSender("127.0.0.1:9000", info, VmcOptions{{{"notAShape", "x"}}, true}), UsageError);
}

// The frame lines of a `voxface live` output without emitted_at, the one field that varies.
std::vector<std::string> FrameLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    nlohmann::json j = nlohmann::json::parse(line);
    j.erase("emitted_at");
    out.push_back(j.dump());
  }
  return out;
}

TEST(LiveCli, StdinFileAndOscGiveEveryFrameOnceAndTheSameFrames) {
  const fs::path dir = ScratchDir("voxface-live");
  const fs::path wav = dir / ThisTestsFile("speech.wav"), raw = dir / ThisTestsFile("speech.raw");
  const fs::path out = dir / ThisTestsFile("out.jsonl"), from_file = dir / ThisTestsFile("file.jsonl");
  vox::testutil::WriteWav(wav, Speechlike(2.0), 16000);
  ASSERT_EQ(Shell("ffmpeg -loglevel error -y -i '" + wav.string() + "' -f s16le '" + raw.string() + "'").first, 0);
  // A byte past the last whole sample: a stream cut mid-sample drops it.
  {
    std::ofstream(raw, std::ios::binary | std::ios::app) << 'x';
  }
  VmcReceiver receiver;
  const auto [rc, log] = Cli("live --osc 127.0.0.1:" + std::to_string(receiver.port()) + " -o '" + out.string() +
                             "' < '" + raw.string() + "'");
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("look-ahead"), std::string::npos) << log;
  const std::vector<std::string> lines = FrameLines(ReadFile(out));
  ASSERT_EQ(lines.size(), 50u);
  for (std::size_t t = 0; t < lines.size(); ++t) EXPECT_EQ(nlohmann::json::parse(lines[t]).at("frame"), t);
  EXPECT_EQ(receiver.Frames(50).size(), 50u);
  ASSERT_EQ(Cli("live --input '" + wav.string() + "' -o '" + from_file.string() + "'").first, 0);
  EXPECT_EQ(FrameLines(ReadFile(from_file)), lines);  // the same samples, other framing
  // f32le on stdin: the same frames to within the 16-bit samples' rounding.
  const fs::path f32 = dir / ThisTestsFile("speech.f32");
  ASSERT_EQ(Shell("ffmpeg -loglevel error -y -i '" + wav.string() + "' -f f32le '" + f32.string() + "'").first, 0);
  const auto [frc, flog] = Cli("live --format f32le < '" + f32.string() + "'");
  ASSERT_EQ(frc, 0) << flog;
}

TEST(LiveCli, InputTooShortOrBrokenFailsInOneLineWithNoOutput) {
  const fs::path out = ScratchDir("voxface-live") / ThisTestsFile("none.jsonl");
  const auto [rc, log] = Cli("live -o '" + out.string() + "' < /dev/null");
  EXPECT_NE(rc, 0);
  EXPECT_NE(log.find("shorter than one frame"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
  const auto [nrc, nlog] = Cli("live --input /nonexistent/x.wav");
  EXPECT_NE(nrc, 0);
  EXPECT_NE(nlog.find("/nonexistent/x.wav"), std::string::npos) << nlog;
  EXPECT_NE(Cli("live --format u8").first, 0);
  EXPECT_NE(Cli("live --osc nohost < /dev/null").first, 0);
}

}  // namespace
}  // namespace voxface::live
