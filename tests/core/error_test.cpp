#include "core/error.h"

#include <gtest/gtest.h>

#include <filesystem>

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
