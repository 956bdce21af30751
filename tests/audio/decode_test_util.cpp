#include "audio/decode_test_util.h"

#include <sndfile.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>

#include "audio/audio_source.h"

namespace vox::audio::testing {

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "vox_decode_XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::vector<float> Sine(double frequency, int rate, double seconds, double amplitude,
                        int channels, double dc) {
  const auto frames = static_cast<std::size_t>(std::lround(seconds * rate));
  std::vector<float> out(frames * static_cast<std::size_t>(channels));
  for (std::size_t i = 0; i < frames; ++i) {
    const double t = static_cast<double>(i) / rate;
    const auto x = static_cast<float>(dc + amplitude * std::sin(2 * std::numbers::pi * frequency * t));
    for (int c = 0; c < channels; ++c) out[i * static_cast<std::size_t>(channels) + c] = x;
  }
  return out;
}

void WriteSndfile(const std::string& path, int format, int rate, int channels,
                  const std::vector<float>& samples) {
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = channels;
  info.format = format;
  if (!sf_format_check(&info)) throw std::runtime_error("libsndfile rejects format for " + path);
  SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
  if (f == nullptr) throw std::runtime_error("sf_open write " + path + ": " + sf_strerror(nullptr));
  sf_command(f, SFC_SET_CLIPPING, nullptr, SF_TRUE);
  const sf_count_t frames = static_cast<sf_count_t>(samples.size()) / channels;
  if (frames > 0 && sf_writef_float(f, samples.data(), frames) != frames) {
    sf_close(f);
    throw std::runtime_error("sf_writef_float " + path);
  }
  sf_close(f);
}

std::vector<float> DecodeFile(const std::string& path, int target_rate) {
  OpenAudioOptions options;
  options.target_rate = target_rate;
  auto source = OpenAudio(path, options);
  return ReadAllSamples(*source);
}

double EstimateFrequency(const std::vector<float>& samples, int rate) {
  const std::size_t begin = samples.size() / 10;
  const std::size_t end = samples.size() - samples.size() / 10;
  double first = -1.0;
  double last = -1.0;
  int crossings = 0;
  for (std::size_t i = begin + 1; i < end; ++i) {
    if (samples[i - 1] < 0.0f && samples[i] >= 0.0f) {
      const double t = static_cast<double>(i - 1) + samples[i - 1] / (samples[i - 1] - samples[i]);
      if (first < 0.0) first = t;
      last = t;
      ++crossings;
    }
  }
  if (crossings < 2) return 0.0;
  return (crossings - 1) * rate / (last - first);
}

double Rms(const std::vector<float>& samples, std::size_t begin, std::size_t end) {
  double sum = 0.0;
  for (std::size_t i = begin; i < end; ++i) sum += double{samples[i]} * samples[i];
  return end > begin ? std::sqrt(sum / static_cast<double>(end - begin)) : 0.0;
}

bool HaveFfmpegCli() { return std::system("ffmpeg -version >/dev/null 2>&1") == 0; }

bool RunFfmpeg(const std::string& args) {
  const std::string command = "ffmpeg -hide_banner -loglevel error -nostdin -y " + args;
  return std::system(command.c_str()) == 0;
}

}  // namespace vox::audio::testing
