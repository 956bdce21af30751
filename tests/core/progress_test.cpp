// vox::ProgressReporter (core/progress.h): an empty one reports nothing, reports are clamped to
// [0, total], and reports from several threads reach the callback one at a time.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "core/progress.h"

namespace vox {
namespace {

struct Report {
  std::string stage, unit;
  int64_t done, total;
};

TEST(ProgressReporter, EmptyReportsNothing) {
  const ProgressReporter none;
  EXPECT_FALSE(none);
  none.Report("analysing", "frames", 1, 2);  // no callback to call: nothing happens
  const ProgressReporter empty{ProgressReporter::Callback{}};
  EXPECT_FALSE(empty);
}

TEST(ProgressReporter, ClampsToTheTotal) {
  std::vector<Report> got;
  const ProgressReporter progress([&](std::string_view stage, std::string_view unit, int64_t done, int64_t total) {
    got.push_back({std::string(stage), std::string(unit), done, total});
  });
  ASSERT_TRUE(progress);
  progress.Report("writing a.mp4", "frames", 5, 10);
  progress.Report("writing a.mp4", "frames", 11, 10);  // a rounding slip past the end
  progress.Report("writing a.mp4", "frames", -1, 10);
  progress.Report("analysing", "frames", 7, 0);        // total unknown: the count as it is
  progress.Report("analysing", "frames", 7, -3);
  ASSERT_EQ(got.size(), 5u);
  EXPECT_EQ(got[0].stage, "writing a.mp4");
  EXPECT_EQ(got[0].unit, "frames");
  EXPECT_EQ(got[0].done, 5);
  EXPECT_EQ(got[1].done, 10);
  EXPECT_EQ(got[2].done, 0);
  EXPECT_EQ(got[3].done, 7);
  EXPECT_EQ(got[3].total, 0);
  EXPECT_EQ(got[4].total, 0);
}

TEST(ProgressReporter, CopiesShareOneLockAcrossThreads) {
  std::atomic<int> inside{0}, overlaps{0};
  int64_t calls = 0;  // written only inside the callback: safe only if it is never concurrent
  const ProgressReporter progress([&](std::string_view, std::string_view, int64_t, int64_t) {
    if (inside.fetch_add(1) != 0) overlaps.fetch_add(1);
    ++calls;
    std::this_thread::yield();
    inside.fetch_sub(1);
  });
  std::vector<std::thread> workers;
  for (int w = 0; w < 4; ++w)
    workers.emplace_back([copy = progress] {
      for (int i = 0; i < 2000; ++i) copy.Report("recognising phones", "frames", i, 2000);
    });
  for (std::thread& t : workers) t.join();
  EXPECT_EQ(overlaps.load(), 0);
  EXPECT_EQ(calls, 8000);
}

}  // namespace
}  // namespace vox
