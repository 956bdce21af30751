// The tracks JSON reader: what `voxface track -o tracks.json` writes reads back (points, edges,
// times, confidences; head-fixed points recomputed), ReadTracksFile tells it from the CSVs by
// content, and malformed files fail with one line naming the file and the problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/shell_util.h"
#include "core/error.h"
#include "track/tracks.h"
#include "track/import/tracks_import.h"

namespace vox::track {
namespace {

namespace fs = std::filesystem;

Tracks Sample() {
  Tracks tr;
  tr.names = {"eye_l_outer", "nose_tip", "chin"};
  tr.edges = {{0, 1}, {1, 2}};
  tr.fps = 30;
  tr.Resize(3, 3);
  for (int t = 0; t < 3; ++t) {
    tr.time_s[t] = t / 30.0;
    for (int k = 0; k < 3; ++k) {
      tr.x(t, k) = 100 + 10 * k + t;
      tr.y(t, k) = 50 + 5 * k - 0.5 * t;
      tr.conf(t, k) = 0.25 * (k + 1);
    }
  }
  RegisterTracks({}, &tr);
  return tr;
}

std::string JsonErrorOf(const std::string& text) {
  try {
    ParseTracksJson(text, "t.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(TracksJson, ReadsBackWhatTheWriterWrote) {
  const Tracks tr = Sample();
  const fs::path p = testutil::ScratchDir("vox_tracks_json_test") / "sample.json";
  WriteTracksJson(tr, p);
  for (const Tracks& back : {ReadTracksJson(p), ReadTracksFile(p, 25)}) {
    ASSERT_EQ(back.names, tr.names);
    EXPECT_EQ(back.edges, tr.edges);
    EXPECT_DOUBLE_EQ(back.fps, 30);  // the file's rate, not the caller's 25
    ASSERT_EQ(back.frames(), 3);
    for (int t = 0; t < 3; ++t) {
      EXPECT_NEAR(back.time_s[t], tr.time_s[t], 1e-12);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(back.x(t, k), tr.x(t, k), 1e-3);  // the writer keeps three decimals
        EXPECT_NEAR(back.conf(t, k), tr.conf(t, k), 1e-3);
        EXPECT_NEAR(back.rx(t, k), tr.rx(t, k), 1e-2);
      }
    }
  }
}

TEST(TracksJson, MissingTimesAndConfidencesDefaultLikeThePlainCsv) {
  const Tracks tr = ParseTracks(R"({"points": ["a", "b"], "frames": [{"x": [1, 2], "y": [3, 4]},
                                   {"x": [1.5, 2], "y": [3, 4.5]}]})", "t.json", 50);
  EXPECT_DOUBLE_EQ(tr.fps, 50);
  EXPECT_DOUBLE_EQ(tr.time_s[1], 0.02);
  EXPECT_DOUBLE_EQ(tr.conf(1, 1), 1.0);
  EXPECT_TRUE(tr.edges.empty());
}

TEST(TracksJson, MalformedFilesNameTheFileAndTheProblem) {
  EXPECT_EQ(JsonErrorOf("{\"points\": [\"a\"]"),
            "t.json: not valid JSON (parse error at line 1, column 17: syntax error while parsing "
            "object - unexpected end of input; expected '}')");
  EXPECT_EQ(JsonErrorOf(R"({"points": ["a"], "frames": [{"x": [1e999], "y": [2]}]})"),
            "t.json: not valid JSON (number overflow parsing '1e999')");
  EXPECT_EQ(JsonErrorOf("[1, 2]"), "t.json: not a tracks JSON (an object with \"points\" and \"frames\")");
  EXPECT_EQ(JsonErrorOf(R"({"points": "a", "frames": []})"), "t.json: \"points\" must be an array of point names");
  EXPECT_EQ(JsonErrorOf(R"({"points": ["a"], "frames": []})"), "t.json: no points or no frames");
  EXPECT_EQ(JsonErrorOf(R"({"points": ["a", "b"], "frames": [{"x": [1], "y": [2, 3]}]})"),
            "t.json: frame 0 \"x\" must hold 2 numbers");
  EXPECT_EQ(JsonErrorOf(R"({"points": ["a"], "frames": [{"x": ["1"], "y": [2]}]})"),
            "t.json: frame 0 \"x\" holds a value that is not a finite number");
  EXPECT_EQ(JsonErrorOf(R"({"points": ["a", "b"], "edges": [[0, 2]], "frames": [{"x": [1, 2], "y": [2, 3]}]})"),
            "t.json: edge [0, 2] is not two distinct points among 2");
  EXPECT_EQ(JsonErrorOf(R"({"fps": -1, "points": ["a"], "frames": [{"x": [1], "y": [2]}]})"),
            "t.json: \"fps\" must be a positive number");
}

}  // namespace
}  // namespace vox::track
