// Reads back the audio track of an MP4 the render stage wrote: libavformat for what the container
// declares (codec, rate, channels, duration), the audio stage's native decoder for the samples,
// and a lag-searched correlation to compare decoded channels with what went in.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "audio/audio_source.h"
#include "ffmpeg/handles.h"

namespace vox::testing {

struct Mp4Audio {
  std::string codec;           // "aac"
  int rate = 0;                // Hz, as the stream declares it
  int channels = 0;
  double duration_s = 0;       // the stream's duration (the edit list's, priming excluded)
  std::vector<float> samples;  // decoded, interleaved, encoder priming removed by FFmpeg
  int64_t frames() const { return channels ? static_cast<int64_t>(samples.size()) / channels : 0; }
};

// The first audio stream of `path`; ADD_FAILUREs (and returns what it has) when there is none.
inline Mp4Audio ProbeMp4Audio(const std::string& path) {
  Mp4Audio out;
  AVFormatContext* raw = nullptr;
  if (avformat_open_input(&raw, path.c_str(), nullptr, nullptr) < 0) {
    ADD_FAILURE() << path << ": libavformat cannot open it";
    return out;
  }
  ffmpeg::InputFormatPtr format(raw);
  if (avformat_find_stream_info(format.get(), nullptr) < 0) ADD_FAILURE() << path << ": no stream info";
  const int index = av_find_best_stream(format.get(), AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0);
  if (index < 0) {
    ADD_FAILURE() << path << ": no audio stream";
    return out;
  }
  const AVStream* stream = format->streams[index];
  out.codec = avcodec_get_name(stream->codecpar->codec_id);
  out.rate = stream->codecpar->sample_rate;
  out.channels = stream->codecpar->ch_layout.nb_channels;
  if (stream->duration != AV_NOPTS_VALUE)
    out.duration_s = static_cast<double>(stream->duration) * av_q2d(stream->time_base);
  auto decoder = audio::OpenNativeAudio(path);
  EXPECT_EQ(decoder->rate(), out.rate);
  EXPECT_EQ(decoder->channels(), out.channels);
  std::vector<float> block(4096 * static_cast<std::size_t>(out.channels));
  while (std::size_t n = decoder->ReadFrames(block.data(), 4096))
    out.samples.insert(out.samples.end(), block.begin(),
                       block.begin() + static_cast<std::ptrdiff_t>(n) * out.channels);
  return out;
}

// Channel `c` of interleaved `x` with `channels` channels.
inline std::vector<float> Channel(const std::vector<float>& x, int channels, int c) {
  std::vector<float> out;
  for (std::size_t i = static_cast<std::size_t>(c); i < x.size(); i += static_cast<std::size_t>(channels))
    out.push_back(x[i]);
  return out;
}

// Normalised correlation of a[i + lag] with b[i] over their overlap.
inline double Correlation(const std::vector<float>& a, const std::vector<float>& b, int lag = 0) {
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const auto j = static_cast<std::ptrdiff_t>(i) + lag;
    if (j < 0 || j >= static_cast<std::ptrdiff_t>(a.size())) continue;
    ab += static_cast<double>(a[static_cast<std::size_t>(j)]) * b[i];
    aa += static_cast<double>(a[static_cast<std::size_t>(j)]) * a[static_cast<std::size_t>(j)];
    bb += static_cast<double>(b[i]) * b[i];
  }
  return aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : 0.0;
}

// The lag in -max_lag..max_lag at which `decoded` best matches `input` (a sweep, so that one
// lag stands out): the codec's offset. Searched on the input's first 16384 samples, which keeps
// a search over a whole AAC frame of lags quick.
inline int BestLag(const std::vector<float>& decoded, const std::vector<float>& input, int max_lag) {
  const auto n = static_cast<std::ptrdiff_t>(std::min<std::size_t>(input.size(), 16384));
  const std::vector<float> head(input.begin(), input.begin() + n);
  int best = 0;
  double best_r = -2;
  for (int lag = -max_lag; lag <= max_lag; ++lag)
    if (const double r = Correlation(decoded, head, lag); r > best_r) best_r = r, best = lag;
  return best;
}

}  // namespace vox::testing
