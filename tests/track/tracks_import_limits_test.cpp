// Track files from anywhere (issue 14): a size implied by the file must be checked against what
// the file holds before anything is allocated, and every failure is one line naming the file.
// Inputs found by the fuzz targets (fuzz/fuzz_tracks.cpp) are kept here as regression cases.
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "track/import/tracks_import.h"

namespace vox::track {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseTracks(text, "t.csv", 25);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// 20000 point columns over 20000 one-field rows: 400 KB of text that once allocated five 20000 x
// 20000 matrices (16 GB) before reading the first row.
TEST(TracksImportLimits, WideHeaderOverShortRowsFailsBeforeAllocating) {
  std::string text = "frame";
  for (int k = 0; k < 20000; ++k) text += ",p" + std::to_string(k) + "_x,p" + std::to_string(k) + "_y";
  text += "\n";
  for (int t = 0; t < 20000; ++t) text += "0\n";
  EXPECT_EQ(ErrorOf(text), "t.csv:2: too few columns (1, the header needs 40001)");
}

}  // namespace
}  // namespace vox::track
