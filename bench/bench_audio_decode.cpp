// Audio decoding speed and memory (issue: decode, downmix and resample to 16 kHz; peak memory
// for a one-hour file at most 200 MB). Three figures, reported separately:
//   BM_DecodeGridClips   the audio of every GRID s1 clip (MPEG-1 Layer II 44.1 kHz stereo in
//                        MPEG-PS, through FFmpeg) including resampling, per pass over all clips;
//   BM_DecodeLongWav     a 10-minute 16-bit WAV through libsndfile, at 44.1 kHz stereo
//                        (resampled) and 16 kHz mono (passthrough, decode cost alone);
//   BM_OneHourPeakRss    streams a one-hour 44.1 kHz stereo 16-bit WAV (635 MB, written once to
//                        /tmp and reused) and reports the process's peak RSS (getrusage). Run it
//                        alone for a clean figure: --benchmark_filter=OneHour
// audio_seconds_per_second is the real-time factor.
#include <sndfile.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "audio/audio_source.h"

namespace {

namespace fs = std::filesystem;
using vox::audio::OpenAudio;

// Pulls the whole stream through a 4096-sample buffer, as the feature extractor will.
std::size_t Drain(const std::string& path) {
  auto source = OpenAudio(path, {});
  std::vector<float> buf(4096);
  std::size_t total = 0;
  while (std::size_t n = source->Read(buf.data(), buf.size())) {
    benchmark::DoNotOptimize(buf.data());
    total += n;
  }
  return total;
}

// Writes (once) a 16-bit WAV of speech-like content: a gliding tone plus seeded noise, so the
// resampler and decoder see a non-trivial signal. Written under a temporary name and renamed,
// so an interrupted run never leaves a short file behind for the next one.
std::string LazyWav(double seconds, int rate, int channels) {
  const fs::path path = fs::temp_directory_path() /
                        ("vox_bench_" + std::to_string(static_cast<int>(seconds)) + "s_" +
                         std::to_string(rate) + "_" + std::to_string(channels) + "ch.wav");
  const auto frames = static_cast<sf_count_t>(seconds * rate);
  std::error_code ec;
  if (fs::file_size(path, ec) == static_cast<std::uintmax_t>(44 + frames * channels * 2))
    return path.string();
  const std::string partial = path.string() + ".partial";
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = channels;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* f = sf_open(partial.c_str(), SFM_WRITE, &info);
  if (f == nullptr) throw std::runtime_error("cannot write " + partial);
  std::mt19937_64 rng(20260101);
  std::normal_distribution<double> noise(0.0, 800.0);
  std::vector<short> block(static_cast<std::size_t>(rate * channels));
  double phase = 0.0;
  for (sf_count_t done = 0; done < frames;) {
    const sf_count_t n = std::min<sf_count_t>(rate, frames - done);
    for (sf_count_t i = 0; i < n; ++i) {
      const double t = static_cast<double>(done + i) / rate;
      phase += 2.0 * M_PI * (150.0 + 50.0 * std::sin(2.0 * M_PI * 0.5 * t)) / rate;
      const double x = 8000.0 * std::sin(phase);
      for (int c = 0; c < channels; ++c)
        block[static_cast<std::size_t>(i * channels + c)] =
            static_cast<short>(std::clamp(x + noise(rng), -32768.0, 32767.0));
    }
    sf_writef_short(f, block.data(), n);
    done += n;
  }
  sf_close(f);
  fs::rename(partial, path);
  return path.string();
}

double PeakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
}

void BM_DecodeGridClips(benchmark::State& state) {
  const fs::path dir = fs::path(VOX_SHARED_DIR) / "data" / "grid-s1" / "video";
  std::vector<std::string> clips;
  if (fs::is_directory(dir))
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().extension() == ".mpg") clips.push_back(entry.path().string());
  if (clips.empty()) {
    state.SkipWithError("../shared/data/grid-s1/video not present");
    return;
  }
  std::sort(clips.begin(), clips.end());
  std::size_t samples = 0;
  for (auto _ : state) {
    samples = 0;
    for (const auto& clip : clips) samples += Drain(clip);
  }
  const double audio_seconds = static_cast<double>(samples) / 16000.0;
  state.counters["clips"] = static_cast<double>(clips.size());
  state.counters["audio_seconds"] = audio_seconds;
  state.counters["audio_seconds_per_second"] =
      benchmark::Counter(audio_seconds, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DecodeGridClips)->Unit(benchmark::kMillisecond);

void BM_DecodeLongWav(benchmark::State& state) {
  const int rate = static_cast<int>(state.range(0));
  const int channels = static_cast<int>(state.range(1));
  const std::string path = LazyWav(600.0, rate, channels);
  std::size_t samples = 0;
  for (auto _ : state) samples = Drain(path);
  state.counters["audio_seconds"] = static_cast<double>(samples) / 16000.0;
  state.counters["audio_seconds_per_second"] = benchmark::Counter(
      static_cast<double>(samples) / 16000.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DecodeLongWav)->Args({44100, 2})->Args({16000, 1})->Unit(benchmark::kMillisecond);

void BM_OneHourPeakRss(benchmark::State& state) {
  const std::string path = LazyWav(3600.0, 44100, 2);
  const double before = PeakRssMb();
  std::size_t samples = 0;
  for (auto _ : state) samples = Drain(path);
  state.counters["audio_seconds"] = static_cast<double>(samples) / 16000.0;
  state.counters["peak_rss_mb"] = PeakRssMb();
  state.counters["rss_growth_mb"] = PeakRssMb() - before;
  state.counters["file_mb"] = static_cast<double>(fs::file_size(path)) / (1024.0 * 1024.0);
}
BENCHMARK(BM_OneHourPeakRss)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
