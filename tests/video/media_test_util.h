// Helpers for tests that make their own media with the ffmpeg CLI in a private temp folder, so the
// suites need no checked-in videos (and never write outside /tmp).
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "video/video_reader.h"

namespace vox::testing {

// Every frame left in READER, each one's pixels copied (the reader reuses its buffers).
inline std::vector<video::VideoFrame> ReadAllFrames(video::VideoReader& reader) {
  std::vector<video::VideoFrame> frames;
  video::VideoFrame f;
  while (reader.Next(&f)) frames.push_back({f.index, f.time_s, f.bgr.clone(), f.gray.clone()});
  return frames;
}

inline bool HaveTool(const std::string& tool) {
  return std::system((tool + " -version >/dev/null 2>&1").c_str()) == 0;
}

// Runs `ffmpeg <args>` quietly; true on success.
inline bool RunFfmpeg(const std::string& args) {
  std::string cmd = "ffmpeg -hide_banner -nostdin -loglevel error -y " + args + " >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

// Runs a shell command and returns its standard output.
inline std::string Capture(const std::string& cmd) {
  std::string out;
  if (FILE* pipe = ::popen(cmd.c_str(), "r")) {
    char buffer[4096];
    while (size_t n = std::fread(buffer, 1, sizeof(buffer), pipe)) out.append(buffer, n);
    ::pclose(pipe);
  }
  return out;
}

// A folder unique to this process and test, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "_" + info->name() : "test";
    for (char& c : name)
      if (c == '/') c = '_';
    path_ = std::filesystem::temp_directory_path() /
            ("vox_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string operator/(const std::string& file) const { return (path_ / file).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string RandomBytes(size_t n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::string s(n, '\0');
  for (char& c : s) c = static_cast<char>(rng() & 0xff);
  return s;
}

}  // namespace vox::testing

#define VOX_REQUIRE_FFMPEG()                                                         \
  do {                                                                               \
    if (!::vox::testing::HaveTool("ffmpeg")) GTEST_SKIP() << "ffmpeg CLI not found"; \
  } while (0)
