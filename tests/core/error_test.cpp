#include "core/error.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/atomic_file.h"

namespace vox {
namespace {

TEST(DescribeException, UnwindsNestedContext) {
  try {
    WithContext("reading clip.wav", [] { Fail("truncated header after {} bytes", 12); });
    FAIL() << "no exception";
  } catch (const std::exception& e) {
    EXPECT_EQ(DescribeException(e), "reading clip.wav: truncated header after 12 bytes");
  }
}

TEST(AtomicFile, LeavesNothingWhenNotCommitted) {
  auto dir = std::filesystem::temp_directory_path() / "vox_atomic_test";
  std::filesystem::create_directories(dir);
  auto path = dir / "out.txt";
  std::filesystem::remove(path);
  {
    AtomicFile file(path);
    file.stream() << "half";
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  for (auto& entry : std::filesystem::directory_iterator(dir)) ADD_FAILURE() << entry.path();
  WriteFileAtomically(path, "whole");
  EXPECT_EQ(ReadFile(path), "whole");
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, MissingFolderIsAClearError) {
  try {
    AtomicFile file("/nonexistent-folder-xyz/out.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder-xyz/out.json"), std::string::npos);
  }
}

TEST(OptionError, StaysOneThroughItsContext) {
  try {
    WithContext("reading a.wav", [] { FailOption("gain {} is outside (0, 10]", 0); });
    FAIL() << "no exception";
  } catch (const OptionError& e) {
    EXPECT_EQ(DescribeException(e), "reading a.wav: gain 0 is outside (0, 10]");
  }
  // A work failure inside a check of the caller's options is the caller's mistake.
  EXPECT_THROW(AsOptionError("--augment", [] { Fail("unknown recipe 'x'"); }), OptionError);
  // And any other failure stays a plain Error.
  try {
    WithContext("reading a.wav", [] { Fail("truncated"); });
  } catch (const OptionError&) {
    ADD_FAILURE() << "a plain failure became an OptionError";
  } catch (const Error&) {
  }
}

// A write that fails says why (issue 23: a full disk said only "write failed"). A file-size
// limit makes write(2) fail the way a full disk does, without a full disk: in a child process,
// so the limit does not reach the other tests.
TEST(AtomicFile, AFailedWriteSaysWhy) {
  auto dir = std::filesystem::temp_directory_path() / "vox_atomic_full";
  std::filesystem::create_directories(dir);
  const auto path = dir / "big.bin";
  const auto report = dir / "report.txt";
  std::filesystem::remove(report);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal
    rlimit old{};
    getrlimit(RLIMIT_FSIZE, &old);
    const rlimit limit{4096, old.rlim_max};
    setrlimit(RLIMIT_FSIZE, &limit);
    std::string message = "no error";
    try {
      WriteFileAtomically(path, std::string(100000, 'x'));
    } catch (const Error& e) {
      message = e.what();
    }
    setrlimit(RLIMIT_FSIZE, &old);  // the soft limit back, to write the report
    FILE* f = std::fopen(report.c_str(), "w");
    if (f != nullptr) std::fputs(message.c_str(), f), std::fclose(f);
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_EQ(ReadFile(report), path.string() + ": write failed: " + std::strerror(EFBIG));
  EXPECT_FALSE(std::filesystem::exists(path));
  for (auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path() != report) ADD_FAILURE() << "left behind: " << entry.path();
  std::filesystem::remove_all(dir);
}

TEST(ReadFile, MissingFileNamesIt) {
  try {
    ReadFile("/no/such/file.vxf");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(DescribeException(e).find("/no/such/file.vxf"), std::string::npos) << DescribeException(e);
  }
}

}  // namespace
}  // namespace vox
