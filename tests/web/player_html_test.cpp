// The page writer: base64 against RFC 4648's test vectors, the data block read back as JSON
// (sizes, delta-coded points, clamping), script-safe escaping, and the errors for bad input.
// The page itself is exercised in a real browser by player_browser_test.cpp.
#include "core/base64.h"
#include "export/player_html.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace vox::exporting {
namespace {

std::vector<std::uint8_t> Bytes(std::string_view s) { return {s.begin(), s.end()}; }

// Three points, four frames, a moving middle point; a fake PNG (the writer checks the signature
// only) and a few bytes of "audio".
PlayerData Small() {
  PlayerData d;
  d.title = "clip.wav";
  d.fps = 25;
  d.point_names = {"a", "b", "c"};
  d.edges = {{0, 1}, {1, 2}};
  d.points.resize(4, 6);
  for (int t = 0; t < 4; ++t) d.points.row(t) << 10, 20, 30 + 0.125 * t, 40 - 1.004 * t, 50, 60;
  d.states = {0, 0, 3, 3};
  d.confidence = Eigen::Vector4d(1, 0.5, 0.25, 1.2);  // 1.2: clamped to 1
  d.mouth_opening = Eigen::Vector4d(0, 0.1, 0.7, -0.1);
  d.cues = {{0, 0.08, 'X'}, {0.08, 0.16, 'B'}};
  d.reference_png = Bytes("\x89PNG\r\n\x1a\nrest");
  d.reference_points.resize(3, 2);
  d.reference_points << 10, 20, 30, 40, 50, 60;
  d.audio_mime = "audio/wav";
  d.audio_bytes = Bytes("RIFF");
  return d;
}

std::string Page(const PlayerData& d) {
  std::ostringstream out;
  WritePlayerHtml(d, out);
  return out.str();
}

// The text of the data block, as the page's JSON.parse sees it.
nlohmann::json DataBlock(const std::string& page) {
  const std::string open = R"(<script type="application/json" id="voxface-data">)";
  const std::size_t a = page.find(open);
  EXPECT_NE(a, std::string::npos);
  const std::size_t b = page.find("</script>", a);
  return nlohmann::json::parse(page.substr(a + open.size(), b - a - open.size()));
}

TEST(Base64, Rfc4648TestVectors) {
  EXPECT_EQ(Base64Encode(Bytes("")), "");
  EXPECT_EQ(Base64Encode(Bytes("f")), "Zg==");
  EXPECT_EQ(Base64Encode(Bytes("fo")), "Zm8=");
  EXPECT_EQ(Base64Encode(Bytes("foo")), "Zm9v");
  EXPECT_EQ(Base64Encode(Bytes("foob")), "Zm9vYg==");
  EXPECT_EQ(Base64Encode(Bytes("fooba")), "Zm9vYmE=");
  EXPECT_EQ(Base64Encode(Bytes("foobar")), "Zm9vYmFy");
}

TEST(Base64, AcrossChunksAndAllByteValues) {
  // 10,000 bytes cross the writer's 3 KiB chunks; each group of three "\xff\xff\xff" is "////".
  const std::vector<std::uint8_t> ones(9999, 0xff);
  EXPECT_EQ(Base64Encode(ones), std::string(13332, '/'));
  std::vector<std::uint8_t> all(256);
  for (int i = 0; i < 256; ++i) all[i] = static_cast<std::uint8_t>(i);
  const std::string e = Base64Encode(all);
  EXPECT_EQ(e.size(), 344u);
  EXPECT_EQ(e.substr(0, 8), "AAECAwQF");
  EXPECT_EQ(e.substr(e.size() - 8), "/P3+/w==");
}

TEST(PlayerTemplate, OneMarkerStrictPolicyNoUrls) {
  const std::string_view page = PlayerTemplate();
  const std::size_t at = page.find(kPlayerDataMarker);
  ASSERT_NE(at, std::string_view::npos);
  EXPECT_EQ(page.find(kPlayerDataMarker, at + 1), std::string_view::npos);
  EXPECT_NE(page.find("Content-Security-Policy\" content=\"default-src 'none';"), std::string_view::npos);
  // Nothing to fetch: no URL of any scheme but the data:/blob: the page makes itself.
  for (const char* scheme : {"http:", "https:", "ws:", "wss:", "//cdn", "src=\"", "href=\""})
    EXPECT_EQ(page.find(scheme), std::string_view::npos) << scheme;
}

TEST(PlayerHtml, DataBlockReadsBack) {
  const PlayerData d = Small();
  const nlohmann::json j = DataBlock(Page(d));
  EXPECT_EQ(j["title"], "clip.wav");
  EXPECT_EQ(j["fps"], 25);
  EXPECT_EQ(j["frames"], 4);
  EXPECT_EQ(j["names"].size(), 3u);
  EXPECT_EQ(j["edges"], nlohmann::json({0, 1, 1, 2}));
  EXPECT_EQ(j["states"], nlohmann::json({0, 0, 3, 3}));
  EXPECT_EQ(j["confidence"], nlohmann::json({1000, 500, 250, 1000}));
  EXPECT_EQ(j["opening"], nlohmann::json({0, 100, 700, 0}));
  EXPECT_EQ(j["cues"][1], nlohmann::json({0.08, 0.16, "B"}));
  EXPECT_EQ(j["reference"]["png"], Base64Encode(d.reference_png));
  EXPECT_EQ(j["reference"]["points"], nlohmann::json({1000, 2000, 3000, 4000, 5000, 6000}));
  EXPECT_EQ(j["audio"]["mime"], "audio/wav");
  EXPECT_EQ(j["audio"]["base64"], "UklGRg==");
  // Points: hundredths, delta-coded per coordinate; the running sums are the rounded values.
  const auto& p = j["points"];
  ASSERT_EQ(p.size(), 24u);
  std::vector<long long> sum(6, 0);
  for (int t = 0; t < 4; ++t)
    for (int c = 0; c < 6; ++c) {
      sum[c] += p[t * 6 + c].get<long long>();
      EXPECT_NEAR(sum[c] / 100.0, d.points(t, c), 0.005) << t << "," << c;
    }
}

TEST(PlayerHtml, MeshOnlyAndSilentPagesHaveNulls) {
  PlayerData d = Small();
  d.reference_png.clear();
  d.reference_points.resize(0, 2);
  d.audio_bytes.clear();
  d.audio_mime.clear();
  const nlohmann::json j = DataBlock(Page(d));
  EXPECT_TRUE(j["reference"].is_null());
  EXPECT_TRUE(j["audio"].is_null());
}

TEST(PlayerHtml, TitleCannotEndTheScript) {
  PlayerData d = Small();
  d.title = "a</script><script>alert(1)</script><!-- & \"q\" \\ \n";
  const std::string page = Page(d);
  const std::string_view tpl = PlayerTemplate();
  const auto count = [](std::string_view s, std::string_view what) {
    int n = 0;
    for (std::size_t at = s.find(what); at != std::string_view::npos; at = s.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count(page, "</script>"), count(tpl, "</script>"));
  EXPECT_EQ(count(page, "<script"), count(tpl, "<script"));
  EXPECT_EQ(count(page, "<!--"), count(tpl, "<!--"));
  EXPECT_EQ(DataBlock(page)["title"], d.title);
}

// The error names the field; `what` is a piece of the message.
void ExpectError(const PlayerData& d, const std::string& what) {
  try {
    Page(d);
    ADD_FAILURE() << "no error for " << what;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(PlayerHtml, RejectsInconsistentData) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  PlayerData d = Small();
  d.points(2, 3) = kNaN;
  ExpectError(d, "points: contains NaN or Inf at row 2, column 3");
  d = Small();
  d.confidence[1] = kNaN;
  ExpectError(d, "confidence: contains NaN");
  d = Small();
  d.mouth_opening[0] = std::numeric_limits<double>::infinity();
  ExpectError(d, "mouth opening: contains NaN");
  d = Small();
  d.reference_points(0, 1) = kNaN;
  ExpectError(d, "reference points: contains NaN");
  d = Small();
  d.states.pop_back();
  ExpectError(d, "3 states for 4 frames");
  d = Small();
  d.mouth_opening.resize(5);
  ExpectError(d, "5 mouth opening values for 4 frames");
  d = Small();
  d.point_names.pop_back();
  ExpectError(d, "points have 6 columns, expected 2 x 2");
  d = Small();
  d.reference_points.resize(2, 2);
  ExpectError(d, "reference points are 2 x 2, expected 3 x 2");
  d = Small();
  d.edges.push_back({1, 3});
  ExpectError(d, "edge 1-3");
  d = Small();
  d.cues.push_back({0.1, 0.2, 'B'});
  ExpectError(d, "cue 2");
  d = Small();
  d.cues[0].shape = 'Q';
  ExpectError(d, "shape 'Q'");
  d = Small();
  d.reference_png = Bytes("GIF89a...");
  ExpectError(d, "not a PNG");
  d = Small();
  d.audio_mime = "";
  ExpectError(d, "audio MIME type");
  d = Small();
  d.fps = 0;
  ExpectError(d, "fps");
  d = Small();
  d.points.resize(0, 6);
  ExpectError(d, "no frames");
}

}  // namespace
}  // namespace vox::exporting
