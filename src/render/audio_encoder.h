// The AAC track of VideoWriter: interleaved float frames in, encoded packets out to the muxer.
// Internal to the render stage (it exposes FFmpeg types); callers use VideoWriter.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "ffmpeg/handles.h"

namespace vox::render {

// Receives each encoded packet with timestamps in the encoder's time base (1 / sample rate).
using PacketSink = std::function<void(AVPacket* packet, AVRational time_base)>;

class AudioEncoder {
 public:
  // Adds an AAC stream to `format` (before its header is written). `name` is the output file,
  // for error messages. Frames at `input_rate` are encoded at that rate when the encoder
  // supports it (all the usual rates, 7.35..96 kHz, do), else resampled to the nearest supported
  // rate above it. `channels` (1..8) get FFmpeg's default layout for that count; `bitrate` is
  // per channel.
  AudioEncoder(const std::string& name, AVFormatContext* format, int input_rate, int channels,
               int bitrate);

  // Encodes `frames` frames of `channels` interleaved samples (full scale = 1.0), emitting whole
  // AAC frames as they fill.
  void Write(const float* interleaved, size_t frames, const PacketSink& sink);
  // Encodes what is buffered (the last, short frame) and drains the encoder.
  void Finish(const PacketSink& sink);

  int64_t frames_in() const { return frames_in_; }
  int channels() const { return channels_; }
  AVStream* stream() const { return stream_; }

 private:
  void EncodeFrame(const float* interleaved, int n, const PacketSink& sink);
  void Resample(const float* interleaved, int frames);
  void Drain(const PacketSink& sink);

  std::string name_;
  AVStream* stream_ = nullptr;  // owned by the format context
  ffmpeg::CodecContextPtr codec_;
  ffmpeg::SwrPtr resampler_;  // null when the input rate is encoded as is
  ffmpeg::FramePtr frame_;
  ffmpeg::PacketPtr packet_;
  std::vector<float> pending_;    // interleaved, at the encoder rate, not yet a whole AAC frame
  std::vector<float> resampled_;  // scratch for the resampler's output
  int input_rate_ = 0;
  int channels_ = 1;
  int64_t next_pts_ = 0;
  int64_t frames_in_ = 0;
};

}  // namespace vox::render
