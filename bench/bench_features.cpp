// Audio feature extraction speed (issue 3 target: the default set at >= 1000x real time on one
// core, i.e. the 300 s of GRID s1 audio in <= 0.3 s). The clips are decoded once with OpenAudio
// before timing (BM_DecodeGrid reports decoding on its own), so the feature benchmarks time
// only FeaturePipeline. Counter "x_realtime" = seconds of audio per second of CPU.
// Compare: bench/wlipsync (node, wLipSync's MFCC + profile matching on the same audio).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "audio/audio_source.h"
#include "features/feature_pipeline.h"
#include "features/periodicity.h"
#include "features/video_alignment.h"

namespace vox::features {
namespace {

constexpr int kRate = 16000;

std::vector<std::string> GridClips() {
  std::vector<std::string> paths;
  const std::filesystem::path dir = std::filesystem::path(VOX_SHARED_DIR) / "data/grid-s1/video";
  if (std::filesystem::exists(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".mpg") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

std::vector<float> Decode(const std::string& path) {
  auto source = audio::OpenAudio(path, audio::OpenAudioOptions{});
  std::vector<float> samples, block(1 << 14);
  while (const std::size_t n = source->Read(block.data(), block.size()))
    samples.insert(samples.end(), block.begin(), block.begin() + n);
  return samples;
}

// The GRID audio, or 100 synthetic 3 s clips when ../shared is absent.
const std::vector<std::vector<float>>& Clips() {
  static const std::vector<std::vector<float>> clips = [] {
    std::vector<std::vector<float>> out;
    for (const auto& path : GridClips()) out.push_back(Decode(path));
    if (out.empty())
      for (int c = 0; c < 100; ++c) {
        std::vector<float> x(3 * kRate);
        for (std::size_t i = 0; i < x.size(); ++i)
          x[i] = static_cast<float>(0.3 * std::sin(2 * std::numbers::pi * (120 + c) * i / kRate));
        out.push_back(std::move(x));
      }
    return out;
  }();
  return clips;
}

// Counts rows without storing them, so the benchmark times extraction, not containers.
struct CountingSink : FrameSink {
  std::int64_t rows = 0;
  double checksum = 0.0;
  void Begin(const std::vector<std::string>&) override {}
  void Row(std::int64_t, double, const double* v) override {
    ++rows;
    checksum += v[0];
  }
  void End() override {}
};

void RunFeatures(benchmark::State& state, const FeaturePipelineOptions& options) {
  const auto& clips = Clips();
  double seconds = 0.0;
  for (const auto& c : clips) seconds += static_cast<double>(c.size()) / kRate;
  std::int64_t rows = 0;
  for (auto _ : state) {
    CountingSink sink;
    for (const auto& clip : clips) {
      FeaturePipeline pipeline(options, kRate, "bench");
      pipeline.Push(clip.data(), clip.size(), &sink);
      pipeline.Finish(&sink);
    }
    rows = sink.rows;
    benchmark::DoNotOptimize(sink.checksum);
  }
  state.counters["clips"] = static_cast<double>(clips.size());
  state.counters["audio_s"] = seconds;
  state.counters["rows"] = static_cast<double>(rows);
  state.counters["x_realtime"] = benchmark::Counter(seconds, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_DefaultSet25Fps(benchmark::State& state) { RunFeatures(state, FeaturePipelineOptions{}); }

void BM_DefaultSetAnalysisRate(benchmark::State& state) {
  FeaturePipelineOptions o;
  o.analysis_rate = true;
  RunFeatures(state, o);
}

void BM_Group(benchmark::State& state, FeatureGroup group) {
  FeaturePipelineOptions o;
  o.features.groups = {group};
  RunFeatures(state, o);
}

void BM_AllGroupsDeltas(benchmark::State& state) {
  FeaturePipelineOptions o;
  o.features.groups = {FeatureGroup::kRastaPlp, FeatureGroup::kPlp,      FeatureGroup::kLpc,
                       FeatureGroup::kLpcc,     FeatureGroup::kFormants, FeatureGroup::kEnergy,
                       FeatureGroup::kBands,    FeatureGroup::kPitch};
  o.deltas = true;
  RunFeatures(state, o);
}

// The periodicity per video frame that animate computes beside the features for the controls'
// breath gate (features/periodicity.h): one 40 ms NSDF per frame at 25 fps.
void BM_FramePeriodicity(benchmark::State& state) {
  const auto& clips = Clips();
  double seconds = 0.0, checksum = 0.0;
  for (const auto& c : clips) seconds += static_cast<double>(c.size()) / kRate;
  for (auto _ : state) {
    for (const auto& clip : clips) {
      FramePeriodicity p(kRate, Rational{25, 1});
      p.Push(clip.data(), clip.size());
      checksum += p.Finish(NumVideoFrames(static_cast<std::int64_t>(clip.size()), kRate, Rational{25, 1})).sum();
    }
    benchmark::DoNotOptimize(checksum);
  }
  state.counters["x_realtime"] = benchmark::Counter(seconds, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_DecodeGrid(benchmark::State& state) {
  const auto paths = GridClips();
  if (paths.empty()) {
    state.SkipWithError("../shared not present");
    return;
  }
  double seconds = 0.0;
  for (auto _ : state) {
    seconds = 0.0;
    for (const auto& p : paths) seconds += static_cast<double>(Decode(p).size()) / kRate;
  }
  state.counters["x_realtime"] = benchmark::Counter(seconds, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_DefaultSet25Fps)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DefaultSetAnalysisRate)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Group, rasta_plp, FeatureGroup::kRastaPlp)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Group, lpcc, FeatureGroup::kLpcc)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Group, energy, FeatureGroup::kEnergy)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Group, formants, FeatureGroup::kFormants)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Group, pitch, FeatureGroup::kPitch)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AllGroupsDeltas)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FramePeriodicity)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DecodeGrid)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace vox::features

BENCHMARK_MAIN();
