// The CLI's progress display (tools/voxface/progress.h) driven by a fake clock, so its rules are
// checked by the time that passes in the test, not on the machine: nothing within 2 s, a bar
// redrawn in place that ends at 100 % with the time taken, an ETA while it runs, plain lines
// every 10 s, the library's log lines printed above the bar, nothing at all with style none.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

#include "progress.h"

namespace vox::cli {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

struct Harness {
  std::string text;
  Clock::time_point now{};
  std::unique_ptr<ProgressDisplay> display;

  explicit Harness(ProgressStyle style, milliseconds after = milliseconds(2000), int width = 80) {
    ProgressDisplay::Settings s;
    s.style = style;
    s.after = after;
    s.width = width;
    display = std::make_unique<ProgressDisplay>(
        s, [this](std::string_view t) { text += t; }, [this] { return now; });
  }
  void At(double seconds, const std::string& stage, int64_t done, int64_t total) {
    now = Clock::time_point{} + milliseconds(static_cast<long long>(seconds * 1000));
    display->Update({stage, "frames", done, total});
  }
};

TEST(ProgressDisplay, NothingForWorkDoneWithinTwoSeconds) {
  Harness h(ProgressStyle::kBar);
  for (int i = 0; i <= 19; ++i) h.At(i * 0.1, "writing a.mp4", i, 100);
  EXPECT_EQ(h.text, "");
  h.At(2.0, "writing a.mp4", 20, 100);
  EXPECT_NE(h.text.find(" 20% ["), std::string::npos) << h.text;
}

TEST(ProgressDisplay, BarRedrawsInPlaceAndEndsAtHundredPercent) {
  Harness h(ProgressStyle::kBar, milliseconds(0));
  for (int i = 0; i <= 100; ++i) h.At(i * 0.1, "writing a.mp4", 15 * i, 1500);
  // Each draw starts at the line's beginning and clears what was left of the last one.
  EXPECT_EQ(h.text.rfind('\r', 0), 0u);
  EXPECT_NE(h.text.find("\x1b[K"), std::string::npos);
  // 80 columns leave the bar 10 of them (the times and the rate keep room for longer values).
  EXPECT_NE(h.text.find("\rwriting a.mp4       50% [#####-----]  750/1500 frames  0:05 ETA 0:05  150/s\x1b[K"),
            std::string::npos)
      << h.text;
  const std::string last = h.text.substr(h.text.rfind('\r'));
  EXPECT_EQ(last, "\rwriting a.mp4      100% [##########] 1500/1500 frames  done in 0:10  150/s\x1b[K\n");
}

TEST(ProgressDisplay, BarFitsTheTerminal) {
  for (int width : {40, 80, 200}) {
    Harness h(ProgressStyle::kBar, milliseconds(0), width);
    for (int i = 0; i <= 10; ++i) h.At(i, "recognising phones in a long file name", 10 * i, 100);
    std::size_t start = 0;
    while ((start = h.text.find('\r', start)) != std::string::npos) {
      const std::size_t end = h.text.find("\x1b[K", start);
      ASSERT_NE(end, std::string::npos);
      EXPECT_LT(static_cast<int>(end - start - 1), width) << "a line that fills the width would wrap";
      start = end;
    }
  }
}

TEST(ProgressDisplay, EachStageGetsItsOwnLine) {
  Harness h(ProgressStyle::kBar, milliseconds(0));
  h.At(0, "analysing", 0, 100);
  h.At(1, "analysing", 40, 100);
  h.At(2, "synthesising", 0, 100);  // the last bar left as it stood, on its own line
  h.At(3, "synthesising", 100, 100);
  h.At(3.5, "synthesising", 100, 100);  // a repeated end draws nothing more
  const std::size_t cut = h.text.find("\n\r");
  ASSERT_NE(cut, std::string::npos) << h.text;
  EXPECT_NE(h.text.substr(0, cut).rfind(" 40% ["), std::string::npos);
  EXPECT_NE(h.text.substr(cut).find("synthesising"), std::string::npos);
  EXPECT_EQ(h.text.back(), '\n');
  EXPECT_EQ(std::count(h.text.begin(), h.text.end(), '\n'), 2);
}

TEST(ProgressDisplay, LogLinesGoAboveTheBar) {
  Harness h(ProgressStyle::kBar, milliseconds(0));
  h.At(0.5, "analysing", 30, 100);
  h.text.clear();
  h.display->Log("animate: a.wav: VTLN warp 0.95");
  EXPECT_EQ(h.text.rfind("\r\x1b[Kanimate: a.wav: VTLN warp 0.95\n\ranalysing", 0), 0u) << h.text;
}

TEST(ProgressDisplay, PlainLinesEveryTenSeconds) {
  Harness h(ProgressStyle::kLines);
  for (int t = 0; t <= 60; ++t) h.At(t, "writing a.mp4", 25 * t, 1500);
  const std::regex line(R"(voxface: writing a\.mp4: \d+/1500 frames \(\d+%\)(, \d:\d\d elapsed, 25\.0 frames/s, ETA \d:\d\d| in 1:00, 25\.0 frames/s))");
  std::vector<std::string> lines;
  std::istringstream in(h.text);
  for (std::string l; std::getline(in, l);) {
    EXPECT_TRUE(std::regex_match(l, line)) << l;
    lines.push_back(l);
  }
  // Each 10 s of the stage, and its end.
  ASSERT_EQ(lines.size(), 6u) << h.text;
  EXPECT_EQ(lines[0], "voxface: writing a.mp4: 250/1500 frames (16%), 0:10 elapsed, 25.0 frames/s, ETA 0:50");
  EXPECT_EQ(lines[4], "voxface: writing a.mp4: 1250/1500 frames (83%), 0:50 elapsed, 25.0 frames/s, ETA 0:10");
  EXPECT_EQ(lines[5], "voxface: writing a.mp4: 1500/1500 frames (100%) in 1:00, 25.0 frames/s");
  EXPECT_EQ(h.text.find('\r'), std::string::npos);
}

TEST(ProgressDisplay, UnknownTotalShowsACount) {
  Harness h(ProgressStyle::kLines, milliseconds(0));
  h.At(0, "analysing", 0, 0);
  h.At(12, "analysing", 300, 0);
  EXPECT_EQ(h.text, "voxface: analysing: 300 frames, 0:12 elapsed, 25.0 frames/s\n");
}

TEST(ProgressDisplay, AStageDoneWithinTenSecondsPrintsNoLine) {
  Harness h(ProgressStyle::kLines);
  for (int t = 0; t <= 30; ++t) h.At(t, "loading the model", t, 100);  // 30 s in one stage
  const std::string before = h.text;
  for (int i = 0; i <= 90; ++i) h.At(30 + i * 0.1, "tracking", i, 90);  // then 9 s of frames
  EXPECT_EQ(h.text, before) << "the 9 s stage said nothing";
  EXPECT_EQ(std::count(before.begin(), before.end(), '\n'), 3) << before;  // at 10, 20 and 30 s
}

TEST(ProgressDisplay, NoRateFromTheFirstMoments) {
  Harness h(ProgressStyle::kBar, milliseconds(0));
  h.At(0, "tracking", 0, 100);
  h.At(0.001, "tracking", 1, 100);  // a frame in a millisecond is no rate to go by
  EXPECT_NE(h.text.rfind("ETA --:--  --/s"), std::string::npos) << h.text;
  h.At(1, "tracking", 10, 100);
  EXPECT_NE(h.text.rfind("ETA 0:09  10.0/s"), std::string::npos) << h.text;
}

TEST(ProgressDisplay, NoneShowsNothing) {
  Harness h(ProgressStyle::kNone, milliseconds(0));
  EXPECT_FALSE(h.display->callback());
  h.At(5, "analysing", 50, 100);
  h.At(9, "analysing", 100, 100);
  EXPECT_EQ(h.text, "");
}

TEST(ProgressDisplay, Durations) {
  EXPECT_EQ(FormatDuration(0), "0:00");
  EXPECT_EQ(FormatDuration(7.4), "0:07");
  EXPECT_EQ(FormatDuration(754), "12:34");
  EXPECT_EQ(FormatDuration(3723), "1:02:03");
  EXPECT_EQ(FormatDuration(-3), "0:00");
}

}  // namespace
}  // namespace vox::cli
