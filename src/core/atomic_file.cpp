#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <system_error>

#include "core/error.h"
#include "core/temporaries.h"

namespace vox {

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)) {
  temp_ = path_;
  temp_ += fmt::format(".tmp-{}", ::getpid());
  if (path_.has_parent_path() && !std::filesystem::is_directory(path_.parent_path()))
    Fail("{}: cannot write: folder {} does not exist", path_.string(), path_.parent_path().string());
  RegisterTemporary(temp_.string());  // before it exists: a signal now finds nothing to unlink
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    UnregisterTemporary(temp_.string());
    Fail("{}: cannot open for writing", path_.string());
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
    UnregisterTemporary(temp_.string());
  }
}

void AtomicFile::FailWrite() const {
  // The stream keeps no error code, and errno may have moved on since the write that failed
  // (it can be any earlier one). One more byte written to the temporary with write(2) fails the
  // same way and says why: "No space left on device", "Disk quota exceeded", "File too large".
  int error = 0;
  const int fd = ::open(temp_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) {
    error = errno;
  } else {
    if (::write(fd, "", 1) < 0) error = errno;
    ::close(fd);
  }
  if (error == 0) Fail("{}: write failed", path_.string());
  Fail("{}: write failed: {}", path_.string(), std::strerror(error));
}

void AtomicFile::Commit() {
  if (out_.is_open()) {
    out_.flush();
    if (!out_) FailWrite();
    out_.close();
    if (!out_) FailWrite();
  }
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  if (ec) Fail("{}: cannot rename temporary into place: {}", path_.string(), ec.message());
  committed_ = true;
  UnregisterTemporary(temp_.string());
}

void WriteFileAtomically(const std::filesystem::path& path, const std::string& contents) {
  AtomicFile file(path);
  file.stream().write(contents.data(), static_cast<std::streamsize>(contents.size()));
  file.Commit();
}

std::string ReadFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) Fail("{}: no such file", path.string());
  if (std::filesystem::is_directory(path, ec)) Fail("{}: is a folder, not a file", path.string());
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail("{}: cannot open for reading", path.string());
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) Fail("{}: read failed", path.string());
  return buffer.str();
}

}  // namespace vox
