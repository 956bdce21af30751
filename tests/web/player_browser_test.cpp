// The page in a real browser (headless Debian chromium): the default model's photo and a
// synthetic motion whose lower lips drop 12 px from frame 25 on. Screenshots at t = 0.2 s (rest)
// and t = 1.5 s (open) must differ inside the mouth and match around the eyes; the rest frame
// must show the photo itself where the page says the face is; and the page must ask the network
// for nothing. Skipped when chromium is not installed (scripts/install-deps installs it).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <nlohmann/json.hpp>

#include "common/shell_util.h"
#include "model/voxface_model.h"
#include "export/player_html.h"

namespace vox::exporting {
namespace {

namespace fs = std::filesystem;
using testutil::Shell;

// A 2 s, 16 kHz mono PCM16 WAV of a 220 Hz tone: the page's audio (never played here).
std::vector<std::uint8_t> ToneWav(double seconds) {
  const std::uint32_t rate = 16000, samples = static_cast<std::uint32_t>(seconds * rate), bytes = 2 * samples;
  std::vector<std::uint8_t> w;
  const auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) w.push_back((v >> (8 * i)) & 0xff);
  };
  const auto u16 = [&](std::uint16_t v) {
    w.push_back(v & 0xff);
    w.push_back(v >> 8);
  };
  const auto tag = [&](const char* s) { w.insert(w.end(), s, s + 4); };
  tag("RIFF");
  u32(36 + bytes);
  tag("WAVE");
  tag("fmt ");
  u32(16);  // fmt chunk size
  u16(1);   // PCM
  u16(1);   // mono
  u32(rate);
  u32(2 * rate);  // bytes per second
  u16(2);         // bytes per frame
  u16(16);        // bits per sample
  tag("data");
  u32(bytes);
  for (std::uint32_t i = 0; i < samples; ++i)
    u16(static_cast<std::uint16_t>(
        static_cast<std::int16_t>(9000 * std::sin(2 * std::numbers::pi * 220 * i / rate))));
  return w;
}

// 50 frames at 25 fps: frames 0-9 at the reference points, 10-24 opening linearly, 25-49 with
// the outer and inner lower lip 12 px below the reference.
PlayerData MouthOpening(const model::VoxfaceModel& m) {
  PlayerData d;
  d.title = "tone.wav";
  d.fps = 25;
  d.point_names = m.face_space.point_names();
  for (const MeshEdge& e : m.mesh_edges) d.edges.emplace_back(e.a, e.b);
  const auto P = static_cast<Eigen::Index>(d.point_names.size());
  const int T = 50;
  d.points.resize(T, 2 * P);
  d.mouth_opening.resize(T);
  for (int t = 0; t < T; ++t) {
    const double open = std::clamp((t - 9) / 16.0, 0.0, 1.0);
    for (Eigen::Index i = 0; i < P; ++i) {
      const bool lower =
          d.point_names[i].starts_with("lip_lower") || d.point_names[i].starts_with("lip_inner_lower");
      d.points(t, 2 * i) = m.reference_points(i, 0);
      d.points(t, 2 * i + 1) = m.reference_points(i, 1) + (lower ? 12 * open : 0);
    }
    d.mouth_opening[t] = open;
    d.states.push_back(t < 10 ? 0 : t < 25 ? 1 : 2);
  }
  d.confidence = Eigen::VectorXd::Constant(T, 0.9);
  d.cues = {{0, 0.4, 'X'}, {0.4, 1.0, 'B'}, {1.0, 2.0, 'D'}};
  d.reference_png = m.reference_png;
  d.reference_points = m.reference_points;
  d.audio_mime = "audio/wav";
  d.audio_bytes = ToneWav(2.0);
  return d;
}

// The bounding box (photo px) of the points whose names start with one of `prefixes`, grown
// by `margin` px and by `below` more downwards.
cv::Rect2d Box(const PlayerData& d, std::initializer_list<const char*> prefixes, double margin,
               double below = 0) {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (std::size_t i = 0; i < d.point_names.size(); ++i)
    for (const char* p : prefixes)
      if (d.point_names[i].starts_with(p)) {
        const double x = d.reference_points(i, 0), y = d.reference_points(i, 1);
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  return {x0 - margin, y0 - margin, x1 - x0 + 2 * margin, y1 - y0 + 2 * margin + below};
}

// Mean absolute difference (0-255, over the three channels) of two images inside `r`.
double MeanDiff(const cv::Mat& a, const cv::Mat& b, const cv::Rect& r) {
  cv::Mat diff;
  cv::absdiff(a(r), b(r), diff);
  const cv::Scalar m = cv::mean(diff);
  return (m[0] + m[1] + m[2]) / 3;
}

// A path as one shell word (the scratch folder is under $TMPDIR, which may hold spaces).
std::string Quote(const fs::path& p) {
  std::string q = "'";
  for (const char c : p.string()) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The remote URLs a file:// page asked for, from chromium's net log: requests whose network
// isolation key is the page's file:// site. The browser's own background requests (time, update,
// account checks) carry no such key, so they are not the page's.
std::vector<std::string> PageRequests(const fs::path& netlog) {
  std::ifstream in(netlog);
  const nlohmann::json log = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  EXPECT_TRUE(log.is_object() && log.contains("events")) << "no readable net log at " << netlog;
  std::vector<std::string> urls;
  if (!log.is_object() || !log.contains("events")) return urls;
  const std::regex remote(R"(^(https?|wss?|ftp)://.*)");
  for (const nlohmann::json& e : log["events"]) {
    const nlohmann::json& p = e.value("params", nlohmann::json::object());
    if (!p.contains("url") || !p.contains("network_isolation_key")) continue;
    const std::string url = p["url"].get<std::string>(), key = p["network_isolation_key"].dump();
    if (std::regex_match(url, remote) && key.find("file://") != std::string::npos &&
        std::find(urls.begin(), urls.end(), url) == urls.end())
      urls.push_back(url);
  }
  return urls;
}

TEST(PlayerBrowser, MouthMovesEyesStayNoNetwork) {
  if (Shell("command -v chromium").first != 0)
    GTEST_SKIP() << "chromium is not installed (scripts/install-deps installs the Debian package)";
  const auto start = std::chrono::steady_clock::now();
  const model::VoxfaceModel m = model::LoadModel(fs::path(VOX_SOURCE_DIR) / "models/default.vxf");
  const PlayerData d = MouthOpening(m);
  const fs::path dir = testutil::ScratchDir("vox_web_player_browser");
  {
    std::ofstream out(dir / "player.html", std::ios::binary);
    WritePlayerHtml(d, out);
  }
  // Each run its own profile (parallel runs would share a lock otherwise); every host name
  // resolves to nothing, so a request the page made would fail fast yet still be in the net log.
  const auto chromium = [&](const std::string& name, const std::string& args, const std::string& page) {
    return "chromium --headless=new --disable-gpu --no-sandbox --no-first-run --mute-audio"
           " --disable-background-networking --disable-component-update --disable-sync"
           " --hide-scrollbars --force-device-scale-factor=1 --window-size=1000,900"
           " --run-all-compositor-stages-before-draw --virtual-time-budget=5000"
           " --host-resolver-rules='MAP * ~NOTFOUND' --user-data-dir=" +
           Quote(dir / ("profile-" + name)) + " " + args + " " + Quote("file://" + (dir / page).string()) +
           " > " + Quote(dir / (name + ".out")) + " 2>/dev/null";
  };
  const fs::path rest = dir / "rest.png", open = dir / "open.png", netlog = dir / "net.json";
  for (const fs::path& f : {rest, open, netlog, dir / "leak-net.json"}) fs::remove(f);
  std::ofstream(dir / "leak.html") << "<!DOCTYPE html><img src=\"http://leak.invalid/x.png\">";
  // Three runs in parallel, each mostly browser start-up (2.5-4 s alone): the two times, each
  // a screenshot and the DOM after the page's scripts ran, and the net log check's control, a
  // page that does make a request.
  const std::string shot = "--dump-dom --screenshot=";
  const auto browser_start = std::chrono::steady_clock::now();
  const auto [rc, log] =
      Shell(chromium("rest", shot + Quote(rest), "player.html#t=0.2") + " & a=$!\n" +
            chromium("open", shot + Quote(open) + " --log-net-log=" + Quote(netlog), "player.html#t=1.5") +
            " & b=$!\n" +
            chromium("leak", "--dump-dom --log-net-log=" + Quote(dir / "leak-net.json"), "leak.html") +
            " & c=$!\nwait $a && wait $b && wait $c");
  ASSERT_EQ(rc, 0) << log;
  const double browser_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - browser_start).count();

  // Each page says it is ready and where the face is: "left,top,scale" in CSS px (= screen px).
  std::string face_at;
  for (const char* run : {"rest", "open"}) {
    std::ifstream in(dir / (std::string(run) + ".out"));
    const std::string dom((std::istreambuf_iterator<char>(in)), {});
    ASSERT_NE(dom.find("data-ready=\"1\""), std::string::npos) << run << ": " << dom.substr(0, 400);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(dom, m, std::regex("data-face=\"([0-9.,]+)\""))) << dom.substr(0, 400);
    if (face_at.empty()) face_at = m[1];
    ASSERT_EQ(face_at, m[1]) << "the face moved on the page between runs";
  }
  std::smatch at;
  ASSERT_TRUE(std::regex_match(face_at, at, std::regex("([0-9.]+),([0-9.]+),([0-9.]+)"))) << face_at;
  const double left = std::stod(at[1]), top = std::stod(at[2]), scale = std::stod(at[3]);
  const auto screen = [&](const cv::Rect2d& r) {
    return cv::Rect(cv::Point(static_cast<int>(std::floor(left + r.x * scale)),
                              static_cast<int>(std::floor(top + r.y * scale))),
                    cv::Point(static_cast<int>(std::ceil(left + r.br().x * scale)),
                              static_cast<int>(std::ceil(top + r.br().y * scale))));
  };

  const cv::Mat a = cv::imread(rest.string()), b = cv::imread(open.string());
  ASSERT_FALSE(a.empty()) << "no screenshot at t=0.2";
  ASSERT_FALSE(b.empty()) << "no screenshot at t=1.5";
  ASSERT_EQ(a.size(), b.size());
  const cv::Rect mouth = screen(Box(d, {"lip", "mouth"}, 3, 12)), eyes = screen(Box(d, {"eye", "brow"}, 6));
  const cv::Rect page(0, 0, a.cols, a.rows);
  ASSERT_EQ(mouth & page, mouth);
  ASSERT_EQ(eyes & page, eyes);
  const double mouth_diff = MeanDiff(a, b, mouth), eye_diff = MeanDiff(a, b, eyes);

  // At rest the warp is the identity: the canvas shows the photo, scaled, where the page says.
  const cv::Mat photo = cv::imdecode(d.reference_png, cv::IMREAD_COLOR);
  const cv::Rect face = screen(cv::Rect2d(0, 0, photo.cols, photo.rows)) & page;
  cv::Mat scaled;
  cv::resize(photo, scaled, face.size(), 0, 0, cv::INTER_LINEAR);
  cv::Mat shown = a(face).clone();
  const double photo_diff = MeanDiff(shown, scaled, cv::Rect(0, 0, face.width, face.height));

  const std::vector<std::string> fetched = PageRequests(netlog),
                                 control = PageRequests(dir / "leak-net.json");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "player browser: mouth diff %.2f, eye diff %.3f, rest vs photo %.2f (of 255); %.1f s, %.1f s of it "
      "chromium\n",
      mouth_diff, eye_diff, photo_diff, seconds, browser_s);
  EXPECT_GT(mouth_diff, 8.0) << "the open mouth should change the mouth region";
  EXPECT_LT(eye_diff, 0.5) << "the eyes should not move";
  EXPECT_LT(photo_diff, 6.0) << "the rest frame should show the reference photo at " << left << "," << top;
  EXPECT_TRUE(fetched.empty()) << "the page asked the network for " << fetched.front();
  // The control page's one request must be found, or the net log check proves nothing.
  EXPECT_EQ(control, std::vector<std::string>{"http://leak.invalid/x.png"});
}

}  // namespace
}  // namespace vox::exporting
