// Helpers shared by the test suites that build inputs with the ffmpeg CLI in a scratch folder.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>

namespace vox::testutil {

// Runs a shell command, returning its exit status and combined stdout/stderr.
inline std::pair<int, std::string> Shell(const std::string& cmd) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::array<char, 512> buf;
  while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int rc = p ? pclose(p) : -1;
  return {WEXITSTATUS(rc), out};
}

// A scratch folder for one test suite under the system temp directory, created on first use.
inline std::filesystem::path ScratchDir(const std::string& suite) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / suite;
  std::filesystem::create_directories(d);
  return d;
}

inline bool HaveFfmpeg() { return Shell("ffmpeg -version").first == 0; }

}  // namespace vox::testutil
