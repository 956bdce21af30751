// Output files are written to a temporary beside the target and renamed into place only when
// complete, so a failed run never leaves a half-written file behind.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace vox {

class AtomicFile {
 public:
  // Opens "<path>.tmp-<pid>" for writing (binary). Throws vox::Error naming `path` on failure.
  explicit AtomicFile(std::filesystem::path path);
  // Removes the temporary if Commit() was not called.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  // Path of the temporary, for writers (FFmpeg, OpenCV) that need a file name, not a stream.
  const std::filesystem::path& temp_path() const { return temp_; }
  // Flushes, checks for write errors and renames the temporary onto the target.
  void Commit();

 private:
  [[noreturn]] void FailWrite() const;

  std::filesystem::path path_;
  std::filesystem::path temp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `contents` to `path` atomically.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& contents);

// Reads a whole file; throws vox::Error naming the file if it is missing or unreadable.
std::string ReadFile(const std::filesystem::path& path);

}  // namespace vox
