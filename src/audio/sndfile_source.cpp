#include "audio/sndfile_source.h"

#include <sndfile.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "core/error.h"

namespace vox::audio {
namespace {

// libsndfile's virtual I/O over bytes in memory (sf_open_virtual): a read-only file whose
// position is ours. Owned by the decoder and outlives its SNDFILE handle.
struct MemoryFile {
  std::shared_ptr<const std::string> bytes;
  sf_count_t pos = 0;

  static sf_count_t Length(void* self) {
    return static_cast<sf_count_t>(static_cast<MemoryFile*>(self)->bytes->size());
  }
  static sf_count_t Seek(sf_count_t offset, int whence, void* self) {
    auto* f = static_cast<MemoryFile*>(self);
    const sf_count_t base = whence == SEEK_SET ? 0 : whence == SEEK_CUR ? f->pos : Length(self);
    // Out of range: libsndfile's own file I/O fails such a seek too (lseek on a regular file
    // allows a position past the end, which reads then see as the end; so do we).
    if (whence != SEEK_SET && whence != SEEK_CUR && whence != SEEK_END) return -1;
    if (offset < -base) return -1;
    f->pos = base + offset;
    return f->pos;
  }
  static sf_count_t Read(void* out, sf_count_t count, void* self) {
    auto* f = static_cast<MemoryFile*>(self);
    const sf_count_t size = Length(self);
    if (count <= 0 || f->pos >= size) return 0;
    const sf_count_t n = std::min(count, size - f->pos);
    std::memcpy(out, f->bytes->data() + f->pos, static_cast<std::size_t>(n));
    f->pos += n;
    return n;
  }
  static sf_count_t Write(const void*, sf_count_t, void*) { return 0; }
  static sf_count_t Tell(void* self) { return static_cast<MemoryFile*>(self)->pos; }
};

class SndfileDecoder final : public FrameDecoder {
 public:
  SndfileDecoder(std::string path, std::unique_ptr<MemoryFile> memory)
      : path_(std::move(path)), memory_(std::move(memory)) {}
  ~SndfileDecoder() override {
    if (file_ != nullptr) sf_close(file_);
  }
  SndfileDecoder(const SndfileDecoder&) = delete;
  SndfileDecoder& operator=(const SndfileDecoder&) = delete;

  // False (and `why` set) when libsndfile does not recognise the input.
  bool Open(std::string& why) {
    if (memory_) {
      static SF_VIRTUAL_IO io = {&MemoryFile::Length, &MemoryFile::Seek, &MemoryFile::Read,
                                 &MemoryFile::Write, &MemoryFile::Tell};
      file_ = sf_open_virtual(&io, SFM_READ, &info_, memory_.get());
    } else {
      file_ = sf_open(path_.c_str(), SFM_READ, &info_);
    }
    if (file_ == nullptr) {
      why = sf_strerror(nullptr);
      // libsndfile ends its messages with a full stop; ours continue after it.
      if (!why.empty() && why.back() == '.') why.pop_back();
      return false;
    }
    // Integer formats are read normalised so full scale maps to 1.0 (-32768 -> -1.0 for
    // 16-bit), which is libsndfile's default; set it explicitly because the [-1, 1] contract
    // depends on it.
    sf_command(file_, SFC_SET_NORM_FLOAT, nullptr, SF_TRUE);
    if (info_.channels <= 0 || info_.samplerate <= 0)
      Fail("{}: invalid header ({} Hz, {} channels)", path_, info_.samplerate, info_.channels);
    return true;
  }

  int rate() const override { return info_.samplerate; }
  int channels() const override { return info_.channels; }
  long long frames() const override { return static_cast<long long>(info_.frames); }

  std::size_t ReadFrames(float* interleaved, std::size_t max_frames) override {
    const sf_count_t n = sf_readf_float(file_, interleaved, static_cast<sf_count_t>(max_frames));
    if (n < 0) Fail("{}: libsndfile read failed: {}", path_, sf_strerror(file_));
    if (n == 0) {
      // sf_readf_float returns 0 both at the end and on a decode error; only the latter sets
      // the error code. A data chunk shorter than its header claims is not an error: we return
      // the samples that are there, as every player does.
      const int code = sf_error(file_);
      if (code != SF_ERR_NO_ERROR)
        Fail("{}: corrupt audio data: {}", path_, sf_error_number(code));
    }
    return static_cast<std::size_t>(n);
  }

 private:
  std::string path_;
  std::unique_ptr<MemoryFile> memory_;  // null for a file on disk
  SNDFILE* file_ = nullptr;
  SF_INFO info_{};
};

std::unique_ptr<FrameDecoder> Open(std::unique_ptr<SndfileDecoder> decoder, std::string& why) {
  if (!decoder->Open(why)) return nullptr;
  return decoder;
}

}  // namespace

std::unique_ptr<FrameDecoder> OpenSndfileDecoder(const std::string& path, std::string& why) {
  return Open(std::make_unique<SndfileDecoder>(path, nullptr), why);
}

std::unique_ptr<FrameDecoder> OpenSndfileDecoder(std::shared_ptr<const std::string> bytes,
                                                 const std::string& name, std::string& why) {
  VOX_ASSERT(bytes != nullptr);
  auto memory = std::make_unique<MemoryFile>();
  memory->bytes = std::move(bytes);
  return Open(std::make_unique<SndfileDecoder>(name, std::move(memory)), why);
}

}  // namespace vox::audio
