// Shell helpers shared by the test suites that build inputs with the ffmpeg CLI.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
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

inline bool HaveFfmpeg() { return Shell("ffmpeg -version").first == 0; }

}  // namespace vox::testutil
