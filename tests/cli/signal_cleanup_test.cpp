// Interrupting the CLI part-way (issue 14 point 5): SIGINT or SIGTERM while an MP4 is being
// written leaves neither the output nor its "OUT.tmp-PID" temporary, and the process still ends
// by the signal (so a shell sees 130 / 143).
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>

#include "common/shell_util.h"

extern char** environ;

namespace vox {
namespace {

namespace fs = std::filesystem;

fs::path LongWav(const fs::path& dir) {
  const fs::path path = dir / "long.wav";
  const int rate = 16000, n = 90 * rate;  // 90 s: several seconds of encoding
  std::ofstream f(path, std::ios::binary);
  auto u32 = [&](uint32_t v) { f.write(reinterpret_cast<const char*>(&v), 4); };
  auto u16 = [&](uint16_t v) { f.write(reinterpret_cast<const char*>(&v), 2); };
  f.write("RIFF", 4), u32(36 + 2 * n), f.write("WAVEfmt ", 8), u32(16), u16(1), u16(1), u32(rate), u32(2 * rate);
  u16(2), u16(16), f.write("data", 4), u32(2 * n);
  for (int i = 0; i < n; ++i) u16(static_cast<uint16_t>(static_cast<int16_t>(5000 * std::sin(i * 0.055) * std::sin(i * 0.0011))));
  return path;
}

bool HasTemporary(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

void InterruptWith(int sig) {
  const fs::path dir = testutil::ScratchDir("voxface_signals") / std::to_string(sig);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path wav = LongWav(dir), out = dir / "out.mp4";
  const std::string cli = VOX_CLI_PATH, in = wav.string(), o = out.string();
  const char* argv[] = {cli.c_str(), "-q", "animate", in.c_str(), "--view", "3d", "-o", o.c_str(), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, cli.c_str(), nullptr, nullptr, const_cast<char**>(argv), environ), 0);
  // Wait for the temporary to appear (the video is being encoded), then interrupt.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!HasTemporary(dir) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(HasTemporary(dir)) << "no temporary appeared";
  ASSERT_EQ(kill(pid, sig), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "status " << status;
  EXPECT_FALSE(HasTemporary(dir));
  EXPECT_FALSE(fs::exists(out));
}

TEST(SignalCleanup, SigintLeavesNoTemporary) { InterruptWith(SIGINT); }
TEST(SignalCleanup, SigtermLeavesNoTemporary) { InterruptWith(SIGTERM); }

}  // namespace
}  // namespace vox
