// Helpers shared by the test suites that run commands (the voxface CLI, the ffmpeg CLI) and read
// the files they write in a scratch folder.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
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

// A scratch folder for one test suite under the system temp directory, created on first use:
// one per build tree (named after the CLI it tests), since two builds' suites may run at once
// (two checkouts, a sanitizer build beside the release one) and would otherwise write the same
// files. Within a build, CTest runs each test in its own process, several at once: a file that a
// test writes goes under a name of its own (ThisTestsFile).
inline std::filesystem::path ScratchDir(const std::string& suite) {
#ifdef VOX_CLI_PATH
  // Appended, not "-" + to_string(...): GCC 12 warns (-Wrestrict, a false positive, its bug
  // 105329) on a literal plus a temporary string.
  std::string build = "-";
  build += std::to_string(std::hash<std::string>{}(VOX_CLI_PATH) % 1000000007u);
#else
  const std::string build;
#endif
  const std::filesystem::path d = std::filesystem::temp_directory_path() / (suite + build);
  std::filesystem::create_directories(d);
  return d;
}

// `name` prefixed with the running test's suite and name ("Head3dCli.WritesGlb.buzz.wav"): a
// file only this test writes, whatever else CTest runs beside it.
inline std::string ThisTestsFile(const std::string& name) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (info == nullptr) return name;
  std::string test = std::string(info->test_suite_name()) + "." + info->name() + "." + name;
  std::replace(test.begin(), test.end(), '/', '_');  // parameterised tests: "Corpus/BadInput..."
  return test;
}

#ifdef VOX_CLI_PATH
// The voxface CLI of this build (VOX_CLI_PATH, set for every test suite) run with ARGS.
inline std::pair<int, std::string> Cli(const std::string& args) {
  return Shell(std::string(VOX_CLI_PATH) + " " + args);
}
#endif

// A file's bytes as they are; "" when it cannot be read.
inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline int CountLines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

inline bool HaveFfmpeg() { return Shell("ffmpeg -version").first == 0; }

}  // namespace vox::testutil
