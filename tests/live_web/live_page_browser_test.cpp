// The live page in a real browser: headless Debian chromium, its microphone a WAV file (chromium's
// fake capture device loops it: 1 s of silence, a spoken sentence, 1.5 s of silence), streams to
// the server and draws the frames that come back. The page's report (/?report=1, read over the
// DevTools protocol) gives, per drawn frame, the loudness of the audio it sent for that frame and
// the mouth's pixels on the canvas: the mouth must move while speech plays and keep still in the
// silences, and the page must show a measured latency. Skipped without chromium or espeak-ng.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <thread>

#include <nlohmann/json.hpp>

#include "common/shell_util.h"
#include "common/wav_util.h"
#include "live_web/live_web_util.h"
#include "voxface/live.hpp"

namespace voxface::live {
namespace {

namespace fs = std::filesystem;

// 16-bit PCM mono samples and rate of a WAV file (espeak-ng's), or empty.
std::vector<int16_t> ReadWav(const fs::path& path, int& rate) {
  std::ifstream in(path, std::ios::binary);
  const std::string b((std::istreambuf_iterator<char>(in)), {});
  std::size_t at = 12;
  std::vector<int16_t> s;
  while (b.size() >= 12 && at + 8 <= b.size()) {
    std::uint32_t size = 0;
    std::memcpy(&size, b.data() + at + 4, 4);
    const std::string id = b.substr(at, 4);
    if (id == "fmt " && at + 16 <= b.size()) std::memcpy(&rate, b.data() + at + 12, 4);
    if (id == "data") {
      const std::size_t n = std::min<std::size_t>(size, b.size() - at - 8) / 2;
      s.resize(n);
      std::memcpy(s.data(), b.data() + at + 8, 2 * n);
      break;
    }
    at += 8 + size + (size & 1);
  }
  return s;
}

struct Row {
  double time = 0, rms = 0, gap = 0, motion = 0, vs_rest = 0, latency = 0;
};

TEST(LivePageBrowser, MouthMovesWithSpeechStillInSilenceLatencyShown) {
  if (!webtest::ChromiumInstalled())
    GTEST_SKIP() << "chromium is not installed (scripts/install-deps installs the Debian package)";
  if (vox::testutil::Shell("command -v espeak-ng").first != 0)
    GTEST_SKIP() << "espeak-ng is not installed: no speech to give the page's microphone";
  SetLogLevel(LogLevel::kQuiet);
  const fs::path dir = vox::testutil::ScratchDir("vox_live_web_page");
  const fs::path spoken = dir / "spoken.wav", microphone = dir / "microphone.wav";
  const auto [rc, out] = vox::testutil::Shell("espeak-ng -v en -s 150 -w '" + spoken.string() +
                                              "' 'Please bring the blue box from the market today.'");
  ASSERT_EQ(rc, 0) << out;
  int rate = 0;
  const std::vector<int16_t> said = ReadWav(spoken, rate);
  ASSERT_GT(rate, 0);
  ASSERT_GT(said.size(), static_cast<std::size_t>(rate)) << "espeak-ng said less than 1 s";
  std::vector<int16_t> samples(static_cast<std::size_t>(rate), 0);
  samples.insert(samples.end(), said.begin(), said.end());
  samples.resize(samples.size() + static_cast<std::size_t>(1.5 * rate), 0);
  vox::testutil::WriteWav(microphone, samples, rate);
  const double file_seconds = static_cast<double>(samples.size()) / rate;

  const Animator animator(Model::Default());
  ServerOptions options;
  options.port = 0;
  Server server(animator, options);
  std::thread serving([&] { server.Run(); });
  struct StopAtEnd {
    Server& server;
    std::thread& thread;
    ~StopAtEnd() {
      server.Stop();
      thread.join();
    }
  } stop_at_end{server, serving};

  const std::string origin = "http://127.0.0.1:" + std::to_string(server.port());
  const auto start = std::chrono::steady_clock::now();
  webtest::Chromium browser({"--use-fake-ui-for-media-stream", "--use-fake-device-for-media-stream",
                             "--use-file-for-fake-audio-capture=" + microphone.string(),
                             "--autoplay-policy=no-user-gesture-required", "--mute-audio",
                             "--force-device-scale-factor=1", "--window-size=1000,800"},
                            origin + "/?report=1", dir / "profile", dir / "chromium.log");
  const std::string connected = browser.Connect(origin, 15);
  ASSERT_EQ(connected, "") << "DevTools: " << connected;
  // One whole loop of the file and a bit: silence at both ends of the speech, seen at least once.
  nlohmann::json report;
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(25)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    // Before the parser has made the page's root element (the first polls of a loaded machine)
    // there is no dataset to read: still loading.
    report = nlohmann::json::parse(browser.Evaluate(
        "JSON.stringify(window.voxfaceLiveReport ? voxfaceLiveReport() : (d => "
        "({status: (d && d.dataset.liveStatus) || 'loading', error: (d && d.dataset.liveError) || ''}))"
        "(document.documentElement))"));
    ASSERT_EQ(report.value("error", ""), "") << report.dump().substr(0, 400);
    if (report.value("sent_seconds", 0.0) > file_seconds + 2) break;
  }
  ASSERT_GT(report.value("sent_seconds", 0.0), file_seconds + 2)
      << "the page streamed too little: " << report.dump().substr(0, 400);
  const std::string shown = browser.Evaluate(
      "JSON.stringify(['latency', 'lookahead', 'behind'].map(id => document.getElementById(id).textContent))");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<Row> rows;
  for (const nlohmann::json& r : report["series"])
    rows.push_back({r[1].get<double>(), r[2].get<double>(), r[3].get<double>(), r[4].get<double>(), r[5].get<double>(),
                    r[6].is_number() ? r[6].get<double>() : NAN});
  ASSERT_GT(rows.size(), 50u) << report.dump().substr(0, 400);
  // Speech: the frame's own audio is loud. Silence: no loud audio within 0.5 s either way, past
  // the look-ahead and the smoothing of eq. 3, so the face has settled.
  const auto loud = [](const Row& r) { return r.rms > 0.02; };
  double speech_motion = 0, silence_motion = 0, speech_rest = 0, silence_rest = 0;
  double gap_lo = 1e9, gap_hi = -1e9, still_lo = 1e9, still_hi = -1e9;
  std::size_t speech = 0, silence = 0;
  for (const Row& r : rows) {
    if (loud(r)) {
      ++speech;
      speech_motion = std::max(speech_motion, r.motion), speech_rest = std::max(speech_rest, r.vs_rest);
      gap_lo = std::min(gap_lo, r.gap), gap_hi = std::max(gap_hi, r.gap);
      continue;
    }
    const bool quiet = std::none_of(rows.begin(), rows.end(), [&](const Row& o) { return loud(o) && std::abs(o.time - r.time) < 0.5; });
    if (!quiet || r.time < 0.5) continue;  // the stream's first half second: its history is empty
    ++silence;
    silence_motion = std::max(silence_motion, r.motion), silence_rest = std::max(silence_rest, r.vs_rest);
    still_lo = std::min(still_lo, r.gap), still_hi = std::max(still_hi, r.gap);
  }
  const nlohmann::json& latency = report["latency_ms"];
  const nlohmann::json& behind = report["behind_ms"];
  std::printf("[ live page ] %.1f s in the browser, %.1f s of audio sent at %d Hz; %d frames received, %d drawn, "
              "%d out of order\n", seconds, report["sent_seconds"].get<double>(), report["rate"].get<int>(),
              report["received"].get<int>(), report["drawn"].get<int>(), report["out_of_order"].get<int>());
  std::printf("[ live page ] round-trip latency ms: median %.1f, p90 %.1f, min %.1f, max %.1f over %d frames; "
              "look-ahead %.1f ms; on screen %s\n", latency.value("median", NAN), latency.value("p90", NAN),
              latency.value("min", NAN), latency.value("max", NAN), latency.value("n", 0),
              report.value("lookahead_ms", NAN), shown.c_str());
  std::printf("[ live page ] face behind the voice ms (a frame's own audio to the frame drawn): median %.1f, p90 %.1f\n",
              behind.value("median", NAN), behind.value("p90", NAN));
  std::printf("[ live page ] mouth box, mean |change| (0-255) frame to frame: speech max %.2f, silence max %.2f; "
              "against the rest face: speech max %.2f, silence max %.2f (%zu speech, %zu silent frames)\n",
              speech_motion, silence_motion, speech_rest, silence_rest, speech, silence);
  std::printf("[ live page ] inner-lip gap px: speech %.2f to %.2f, silence %.2f to %.2f\n", gap_lo, gap_hi, still_lo,
              still_hi);

  EXPECT_EQ(report["out_of_order"].get<int>(), 0);
  ASSERT_GT(speech, 10u);
  ASSERT_GT(silence, 10u);
  EXPECT_GT(speech_motion, 2.0);
  EXPECT_GT(speech_motion, 4 * silence_motion + 1.0);
  EXPECT_GT(gap_hi - gap_lo, 2 * (still_hi - still_lo) + 0.5);
  ASSERT_GT(latency.value("n", 0), 10);
  EXPECT_GT(latency["median"].get<double>(), 0);
  EXPECT_LT(latency["median"].get<double>(), 2000);
  // The face is behind its own audio by the look-ahead at least (up to a chunk's timing).
  EXPECT_GT(behind["median"].get<double>(), latency["median"].get<double>());
  EXPECT_GT(behind["median"].get<double>(), 0.5 * report.value("lookahead_ms", 0.0));
  const nlohmann::json on_screen = nlohmann::json::parse(shown);
  EXPECT_GT(std::atof(on_screen[0].get<std::string>().c_str()), 0) << "no latency on screen: " << shown;
  EXPECT_EQ(on_screen[1].get<std::string>(), std::to_string(std::lround(report.value("lookahead_ms", 0.0)))) << shown;
}

}  // namespace
}  // namespace voxface::live
