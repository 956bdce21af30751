#include "audio/sndfile_source.h"

#include <sndfile.h>

#include "core/error.h"

namespace vox::audio {
namespace {

class SndfileDecoder final : public FrameDecoder {
 public:
  SndfileDecoder(SNDFILE* file, const SF_INFO& info, std::string path)
      : file_(file), info_(info), path_(std::move(path)) {}
  ~SndfileDecoder() override { sf_close(file_); }
  SndfileDecoder(const SndfileDecoder&) = delete;
  SndfileDecoder& operator=(const SndfileDecoder&) = delete;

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
  SNDFILE* file_;
  SF_INFO info_;
  std::string path_;
};

}  // namespace

std::unique_ptr<FrameDecoder> OpenSndfileDecoder(const std::string& path, std::string& why) {
  SF_INFO info{};
  SNDFILE* file = sf_open(path.c_str(), SFM_READ, &info);
  if (file == nullptr) {
    why = sf_strerror(nullptr);
    // libsndfile ends its messages with a full stop; ours continue after it.
    if (!why.empty() && why.back() == '.') why.pop_back();
    return nullptr;
  }
  // Integer formats are read normalised so full scale maps to 1.0 (-32768 -> -1.0 for 16-bit),
  // which is libsndfile's default; set it explicitly because the [-1, 1] contract depends on it.
  sf_command(file, SFC_SET_NORM_FLOAT, nullptr, SF_TRUE);
  if (info.channels <= 0 || info.samplerate <= 0) {
    sf_close(file);
    Fail("{}: invalid header ({} Hz, {} channels)", path, info.samplerate, info.channels);
  }
  return std::make_unique<SndfileDecoder>(file, info, path);
}

}  // namespace vox::audio
