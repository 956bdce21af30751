// End-to-end latency of a live stream (issue 24 acceptance): a speech file pushed in real time in
// 10 ms pieces, as a microphone callback delivers them; for each frame, the time from the piece
// holding the frame's own instant (its time t) entering Push to the frame leaving the callback:
// the look-ahead the frame waited for plus the processing. Against the stated look-ahead.
//   live_latency FILE.wav [LAG]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "voxface/live.hpp"
#include "voxface/voxface.hpp"

int main(int argc, char** argv) {
  if (argc < 2) return std::fprintf(stderr, "usage: %s FILE [LAG]\n", argv[0]), 2;
  using Clock = std::chrono::steady_clock;
  voxface::SetLogLevel(voxface::LogLevel::kQuiet);
  auto input = voxface::live::AudioInput::Open(argv[1], {});
  const int rate = input->sample_rate(), channels = input->channels();
  std::vector<float> audio;
  std::vector<float> piece(static_cast<std::size_t>(rate / 100 * channels));
  while (const std::size_t n = input->Read(piece.data(), static_cast<std::size_t>(rate / 100)))
    audio.insert(audio.end(), piece.begin(), piece.begin() + static_cast<std::ptrdiff_t>(n * channels));
  const voxface::Animator animator(voxface::Model::Default());
  voxface::StreamOptions o;
  o.lag = argc > 2 ? std::stoi(argv[2]) : 1;
  o.keep_motion = false;
  std::vector<Clock::time_point> pushed_at;  // per piece, when it entered Push
  std::vector<double> latency_ms, processing_ms;
  double lookahead = 0;
  bool pushing = true;  // frames Finish delivers wait for the end of the input, not for audio
  const std::size_t step = static_cast<std::size_t>(rate / 100);
  voxface::Stream stream = animator.Start(rate, channels, [&](const voxface::Frame& f) {
    const auto now = Clock::now();
    const auto piece_index = static_cast<std::size_t>(f.time * rate) / step;  // the piece holding t
    if (pushing) latency_ms.push_back(std::chrono::duration<double, std::milli>(now - pushed_at[piece_index]).count());
    // The measure: from the piece holding the last sample the frame needs (t plus the
    // stated look-ahead) entering Push to the frame leaving, plus that look-ahead.
    const auto last = static_cast<std::size_t>((f.time + lookahead) * rate) / step;
    if (pushing && last < pushed_at.size())
      processing_ms.push_back(std::chrono::duration<double, std::milli>(now - pushed_at[last]).count());
  }, o);
  lookahead = stream.lookahead_seconds();
  const auto start = Clock::now();
  const std::size_t frames = audio.size() / static_cast<std::size_t>(channels);
  for (std::size_t at = 0, i = 0; at < frames; at += step, ++i) {
    std::this_thread::sleep_until(start + std::chrono::microseconds(static_cast<long>(1e6 * at / rate)));
    pushed_at.push_back(Clock::now());
    const std::size_t n = std::min(step, frames - at);
    stream.Push(audio.data() + at * static_cast<std::size_t>(channels), n * static_cast<std::size_t>(channels));
  }
  pushing = false;
  stream.Finish();
  std::sort(latency_ms.begin(), latency_ms.end());
  const auto at = [&](double q) { return latency_ms[static_cast<std::size_t>(q * (latency_ms.size() - 1))]; };
  std::printf("%s, lag %d: stated look-ahead %.1f ms; %zu frames: from the audio at a frame's time entering Push "
              "to the frame leaving, median %.1f ms, p95 %.1f ms, max %.1f ms (a 10 ms piece's granularity)\n",
              argv[1], o.lag, 1000 * lookahead, latency_ms.size(), at(0.5), at(0.95), latency_ms.back());
  std::sort(processing_ms.begin(), processing_ms.end());
  if (!processing_ms.empty())
    std::printf("  after the last needed sample entered Push: max %.3f ms; plus the stated look-ahead: %.1f ms "
                "(%zu frames; the others left before it, the look-ahead being a worst case)\n",
                processing_ms.back(), processing_ms.back() + 1000 * lookahead, processing_ms.size());
  return 0;
}
