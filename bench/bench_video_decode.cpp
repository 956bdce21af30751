// Decoding speed of the GRID clips (360x288 MPEG-1 in MPEG-PS, 25 fps, ~75 frames each):
// frames/s through OpenVideo -> Next (decode + BGR + gray), the tracker's input cost; per CPU
// second of the calling thread for threads:1, so the figure holds on a busy machine.
// Single-threaded by default like every bench here; /threads:2 and /threads:0 (one per core)
// show what decoder threads buy. Skips with a message when ../shared is absent.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "video/video_reader.h"

namespace {

// Ten clips: enough to average over content, short enough for a 2-core CI box.
constexpr size_t kClips = 10;

std::vector<std::string> GridClips() {
  std::vector<std::string> clips;
  std::filesystem::path dir = std::filesystem::path(VOX_SHARED_DIR) / "data/grid-s1/video";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return clips;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".mpg") clips.push_back(entry.path().string());
  std::sort(clips.begin(), clips.end());  // same clips on every run
  if (clips.size() > kClips) clips.resize(kClips);
  return clips;
}

// Whole clips: open (probing the stream) plus every frame, as the tracker sees them.
void BM_DecodeGridClips(benchmark::State& state) {
  const auto clips = GridClips();
  if (clips.empty()) {
    state.SkipWithError("../shared not present: no GRID clips to decode");
    return;
  }
  vox::video::VideoReaderOptions options;
  options.threads = static_cast<int>(state.range(0));
  vox::video::VideoFrame frame;
  int64_t frames = 0;
  for (auto _ : state) {
    for (const auto& clip : clips) {
      auto reader = vox::video::OpenVideo(clip, options);
      while (reader->Next(&frame)) ++frames;
    }
    benchmark::DoNotOptimize(frame.gray.data);
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.counters["frames_per_clip"] = static_cast<double>(frames) / static_cast<double>(state.iterations() * clips.size());
}
BENCHMARK(BM_DecodeGridClips)->ArgName("threads")->Arg(1)->Unit(benchmark::kMillisecond);
// With decoder threads the work leaves the calling thread, so only wall time is meaningful (and
// only on an otherwise idle machine).
BENCHMARK(BM_DecodeGridClips)->ArgName("threads")->Arg(2)->Arg(0)->UseRealTime()->Unit(benchmark::kMillisecond);

// Opening alone (format probe, stream info, decoder set-up): the per-clip overhead.
void BM_OpenGridClip(benchmark::State& state) {
  const auto clips = GridClips();
  if (clips.empty()) {
    state.SkipWithError("../shared not present: no GRID clips to open");
    return;
  }
  for (auto _ : state) {
    auto reader = vox::video::OpenVideo(clips.front());
    benchmark::DoNotOptimize(reader->info().width);
  }
}
BENCHMARK(BM_OpenGridClip)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
