// Track files: CSV and JSON writers (atomic, the issue's columns) and the importers (OpenFace
// 2.0 CSV with its leading-space headers, plain CSV with and without a header).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "common/shell_util.h"
#include "core/error.h"
#include "track/tracks.h"
#include "track/import/tracks_import.h"

namespace vox::track {
namespace {

namespace fs = std::filesystem;

void Write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

Tracks Small() {
  Tracks tr;
  tr.names = {"eye_l_outer", "nose_tip", "chin"};
  tr.edges = {{0, 1}, {1, 2}};
  tr.fps = 25;
  tr.Resize(2, 3);
  for (int t = 0; t < 2; ++t) {
    tr.time_s[t] = t / 25.0;
    for (int k = 0; k < 3; ++k) {
      tr.x(t, k) = 10 * k + t;
      tr.y(t, k) = 5 * k - t * 0.5;
      tr.conf(t, k) = 0.25 * (k + 1);
    }
  }
  RegisterTracks({}, &tr);
  return tr;
}

TEST(TracksIo, CsvHasTheIssueColumnsAndReadsBack) {
  const Tracks tr = Small();
  const fs::path p = testutil::ScratchDir("vox_track_io_test") / "small.csv";
  WriteTracks(tr, p);
  const std::string text = ReadFile(p);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "frame,time,eye_l_outer_x,eye_l_outer_y,eye_l_outer_rx,eye_l_outer_ry,eye_l_outer_conf,"
            "nose_tip_x,nose_tip_y,nose_tip_rx,nose_tip_ry,nose_tip_conf,chin_x,chin_y,chin_rx,chin_ry,chin_conf");
  const Tracks back = ReadPointsCsv(p);
  ASSERT_EQ(back.names, tr.names);
  ASSERT_EQ(back.frames(), 2);
  EXPECT_NEAR(back.x(1, 2), 21, 1e-9);
  EXPECT_NEAR(back.y(1, 1), 4.5, 1e-9);
  EXPECT_NEAR(back.conf(0, 2), 0.75, 1e-9);
  EXPECT_NEAR(back.time_s[1], 0.04, 1e-9);
}

TEST(TracksIo, JsonCarriesFpsNamesEdgesAndFrames) {
  const fs::path p = testutil::ScratchDir("vox_track_io_test") / "small.json";
  WriteTracks(Small(), p);
  const auto j = nlohmann::json::parse(ReadFile(p));
  EXPECT_EQ(j["fps"], 25.0);
  EXPECT_EQ(j["points"][1], "nose_tip");
  EXPECT_EQ(j["edges"][1][0], 1);
  ASSERT_EQ(j["frames"].size(), 2u);
  EXPECT_EQ(j["frames"][1]["x"][2], 21.0);
  EXPECT_EQ(j["frames"][0]["conf"][0], 0.25);
  EXPECT_TRUE(j["frames"][1].contains("rx"));
}

TEST(TracksIo, UnknownExtensionAndNanAreRefusedWithoutAFile) {
  EXPECT_THROW(WriteTracks(Small(), testutil::ScratchDir("vox_track_io_test") / "t.txt"), Error);
  Tracks bad = Small();
  bad.x(0, 0) = std::nan("");
  const fs::path p = testutil::ScratchDir("vox_track_io_test") / "nan.csv";
  fs::remove(p);
  EXPECT_THROW(WriteTracks(bad, p), Error);
  EXPECT_FALSE(fs::exists(p));
}

TEST(TracksImport, OpenFaceCsvWithLeadingSpaces) {
  std::string header = "frame, face_id, timestamp, confidence, success";
  for (int k = 0; k < 68; ++k) header += ", x_" + std::to_string(k);
  for (int k = 0; k < 68; ++k) header += ", y_" + std::to_string(k);
  header += ", AU01_r\n";
  std::string body;
  for (int f = 1; f <= 3; ++f) {
    body += std::to_string(f) + ", 0, " + std::to_string(0.04 * (f - 1)) + ", 0.98, " + (f == 3 ? "0" : "1");
    for (int k = 0; k < 68; ++k) body += ", " + std::to_string(100 + k + f);  // x shifts 1 px/frame
    for (int k = 0; k < 68; ++k) body += ", " + std::to_string(50 + 0.5 * k);
    body += ", 0.3\n";
  }
  const fs::path p = testutil::ScratchDir("vox_track_io_test") / "openface.csv";
  Write(p, header + body);
  const Tracks tr = ReadOpenFaceCsv(p);
  ASSERT_EQ(tr.points(), 68);
  ASSERT_EQ(tr.frames(), 3);
  EXPECT_EQ(tr.names[36], "eye_l_outer");
  EXPECT_DOUBLE_EQ(tr.x(1, 5), 107);
  EXPECT_DOUBLE_EQ(tr.y(2, 10), 55);
  EXPECT_DOUBLE_EQ(tr.conf(0, 0), 0.98);
  EXPECT_DOUBLE_EQ(tr.conf(2, 0), 0.0) << "success = 0";
  EXPECT_NEAR(tr.fps, 25, 1e-6);
  EXPECT_NEAR(tr.time_s[2], 0.08, 1e-9);
  EXPECT_NEAR(tr.rx(1, 5), 106, 1e-6) << "the 1 px shift is head motion, registered away";
}

TEST(TracksImport, OpenFaceMissingColumnIsAClearError) {
  const fs::path p = testutil::ScratchDir("vox_track_io_test") / "not_openface.csv";
  Write(p, "frame, timestamp, confidence, success, x_0, y_0\n1, 0, 1, 1, 3, 4\n");
  try {
    ReadOpenFaceCsv(p);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x_1"), std::string::npos) << e.what();
  }
}

TEST(TracksImport, PlainCsvWithoutHeader) {
  const fs::path p = testutil::ScratchDir("vox_track_io_test") / "plain.csv";
  Write(p, "0,10,20,30,40\n1,11,21,31,41\n2,12,22,32,42\n");
  const Tracks tr = ReadPointsCsv(p, {.fps = 50});
  ASSERT_EQ(tr.names, (std::vector<std::string>{"p0", "p1"}));
  EXPECT_EQ(tr.frames(), 3);
  EXPECT_DOUBLE_EQ(tr.x(2, 1), 32);
  EXPECT_DOUBLE_EQ(tr.y(1, 0), 21);
  EXPECT_DOUBLE_EQ(tr.time_s[2], 0.04);
  EXPECT_DOUBLE_EQ(tr.conf(1, 1), 1.0);
}

TEST(TracksImport, PlainCsvErrorsNameTheLine) {
  const fs::path p = testutil::ScratchDir("vox_track_io_test") / "bad_plain.csv";
  Write(p, "0,10,20\n1,11,abc\n");
  try {
    ReadPointsCsv(p);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad_plain.csv:2"), std::string::npos) << e.what();
  }
  Write(p, "0,10,20,30\n");
  EXPECT_THROW(ReadPointsCsv(p), Error) << "odd number of coordinates";
}

TEST(TracksImport, ReadTracksFileTellsOpenFaceFromPlainCsv) {
  const fs::path plain = testutil::ScratchDir("vox_track_io_test") / "plain.csv";
  std::ofstream(plain) << "frame,time,a_x,a_y,b_x,b_y\n0,0,1,2,3,4\n1,0.04,1.5,2,3,4.5\n";
  const Tracks p = ReadTracksFile(plain, 25);
  EXPECT_EQ(p.names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(p.frames(), 2);
  EXPECT_DOUBLE_EQ(p.x(1, 0), 1.5);

  const fs::path of = testutil::ScratchDir("vox_track_io_test") / "openface.csv";
  {
    std::ofstream f(of);
    f << "frame, face_id, timestamp, confidence, success";
    for (int k = 0; k < 68; ++k) f << ", x_" << k;
    for (int k = 0; k < 68; ++k) f << ", y_" << k;
    f << "\n";
    for (int t = 0; t < 3; ++t) {
      f << t + 1 << ", 0, " << 0.04 * t << ", 0.98, 1";
      for (int k = 0; k < 68; ++k) f << ", " << 100 + k + t;
      for (int k = 0; k < 68; ++k) f << ", " << 200 + (k % 17) * 3;
      f << "\n";
    }
  }
  const Tracks o = ReadTracksFile(of, 25);
  ASSERT_EQ(o.points(), 68);
  EXPECT_EQ(o.names[36], "eye_l_outer");
  EXPECT_EQ(o.names[62], "lip_inner_upper_mid");
  EXPECT_EQ(o.frames(), 3);
  EXPECT_NEAR(o.fps, 25, 1e-9);
  EXPECT_DOUBLE_EQ(o.x(2, 5), 107);

  EXPECT_THROW(ReadTracksFile(testutil::ScratchDir("vox_track_io_test") / "missing.csv", 25), Error);
}

}  // namespace
}  // namespace vox::track
