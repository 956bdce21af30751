// Helpers for the decode tests: a self-deleting temp directory, signal generators, files
// written with libsndfile (SFM_WRITE) and the ffmpeg CLI, and a frequency estimate.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace vox::audio::testing {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// `channels` interleaved copies of amplitude * sin(2 pi f t) + dc, `seconds` long.
std::vector<float> Sine(double frequency, int rate, double seconds, double amplitude,
                        int channels = 1, double dc = 0.0);

// Writes interleaved `samples` with libsndfile; `format` is SF_FORMAT_* major | subtype.
// Clipping is on so full-scale floats become full-scale integers instead of wrapping.
void WriteSndfile(const std::string& path, int format, int rate, int channels,
                  const std::vector<float>& samples);

// Decodes `path` completely with OpenAudio at `target_rate`.
std::vector<float> DecodeFile(const std::string& path, int target_rate = 16000);

// Frequency of a clean sine from its rising zero crossings (linear interpolation), ignoring
// the first and last 10% of the signal where filters ring.
double EstimateFrequency(const std::vector<float>& samples, int rate);

double Rms(const std::vector<float>& samples, std::size_t begin, std::size_t end);

// True when the ffmpeg CLI runs; RunFfmpeg runs it with `args` quietly and returns success.
bool HaveFfmpegCli();
bool RunFfmpeg(const std::string& args);

}  // namespace vox::audio::testing
