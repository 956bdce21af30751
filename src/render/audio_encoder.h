// The AAC track of VideoWriter: mono float samples in, encoded packets out to the muxer.
// Internal to the render stage (it exposes FFmpeg types); callers use VideoWriter.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "video/ffmpeg_util.h"

namespace vox::render {

// Receives each encoded packet with timestamps in the encoder's time base (1 / sample rate).
using PacketSink = std::function<void(AVPacket* packet, AVRational time_base)>;

class AudioEncoder {
 public:
  // Adds an AAC stream to `format` (before its header is written). `name` is the output file,
  // for error messages. Samples at `input_rate` are encoded at that rate when the encoder
  // supports it (16 kHz does), else resampled to 48 kHz.
  AudioEncoder(const std::string& name, AVFormatContext* format, int input_rate, int bitrate);

  // Encodes mono samples (full scale = 1.0), emitting whole AAC frames as they fill.
  void Write(const float* samples, size_t n, const PacketSink& sink);
  // Encodes what is buffered (the last, short frame) and drains the encoder.
  void Finish(const PacketSink& sink);

  int64_t samples_in() const { return samples_in_; }
  AVStream* stream() const { return stream_; }

 private:
  void EncodeFrame(const float* samples, int n, const PacketSink& sink);
  void Drain(const PacketSink& sink);

  std::string name_;
  AVStream* stream_ = nullptr;  // owned by the format context
  video::CodecContextPtr codec_;
  video::SwrPtr resampler_;  // null when the input rate is encoded as is
  video::FramePtr frame_;
  video::PacketPtr packet_;
  std::vector<float> pending_;    // samples at the encoder rate not yet a whole frame
  std::vector<float> resampled_;  // scratch for the resampler's output
  int input_rate_ = 0;
  int64_t next_pts_ = 0;
  int64_t samples_in_ = 0;
};

}  // namespace vox::render
