// Audio input as a pull stream of mono float samples at the analysis rate, so that an hour of
// audio never has to sit in memory (issue: peak memory for a one-hour file at most 200 MB).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "audio/frame_decoder.h"

namespace vox::audio {

struct OpenAudioOptions {
  // Rate every source is resampled to (soxr). 16 kHz: the rastamat / speech-recognition
  // convention, and it keeps the 3-8 kHz sonorant band below Nyquist.
  int target_rate = 16000;
  // Sample rate of raw PCM read from standard input ("-"); 0 means "not given" (an error for "-").
  int raw_rate = 0;
  // Channel count of raw PCM on standard input (interleaved signed 16-bit little-endian).
  int raw_channels = 1;
  // Longest recording accepted, seconds (docs/limits.md). 4 hours: a film's dialogue at most;
  // animate holds per-frame matrices (~100 MB an hour at 25 fps) and a longer file is more
  // likely a mistake than speech. A file whose header says longer fails at once; a stream
  // without a length fails when it passes the limit.
  double max_seconds = 4 * 3600.0;

  // Throws vox::Error for a target rate outside 4..384 kHz, a negative/absurd raw format or a
  // limit that is not positive.
  void Validate() const;
};

// A decoded, downmixed, resampled stream. Not thread-safe; one reader at a time.
class AudioSource {
 public:
  virtual ~AudioSource() = default;
  // Rate of the samples Read() returns (== OpenAudioOptions::target_rate).
  virtual int sample_rate() const = 0;
  // Rate and channel count of the file before downmix and resampling, for reports.
  virtual int source_rate() const = 0;
  virtual int source_channels() const = 0;
  // Name used in error messages (the path, or "<stdin>").
  virtual const std::string& name() const = 0;
  // Fills up to `max_samples` mono samples in [-1, 1] (full scale = 1.0); returns how many were
  // written, 0 only at the end of the stream. Throws vox::Error naming the file on corrupt data
  // or a NaN/Inf sample. Channels are averaged; samples beyond full scale (float files, or
  // resampler overshoot on clipped audio) are clamped to +-1; DC is kept. A file resampled
  // from rate r with n frames yields round(n * target_rate / r) samples (within a sample).
  virtual std::size_t Read(float* out, std::size_t max_samples) = 0;
  // How many samples Read gives in all, where the file's header says (its frame count resampled,
  // so within a sample or two): for progress reports, never for bounds. -1 when not known (raw
  // PCM on stdin, a container without a length). By default -1 (decode_pipeline.cpp).
  virtual std::int64_t length() const;
};

// Opens any supported input: WAV/FLAC/Ogg/MP3 (libsndfile), the audio track of a video or other
// container (FFmpeg), or "-" for raw PCM on stdin. Throws vox::Error naming `path` on a missing,
// empty, unreadable or audio-less file. A valid file with zero frames (a header and no data)
// opens fine and Read() returns 0 at once: it is a well-formed empty recording, and the caller
// decides whether "no audio" is an error for its purpose.
// Dispatch: known container extensions (.mpg .mp4 .mov .mkv ...) go to FFmpeg; everything else
// tries libsndfile first and FFmpeg second, and the error quotes both when neither reads it.
std::unique_ptr<AudioSource> OpenAudio(const std::string& path, const OpenAudioOptions& options);

// The same from a file's bytes in memory (a download, an archive member, a fuzz input), shared
// rather than copied and kept alive by the source. `name` is used in errors and stands for the
// path in the dispatch: a container extension goes to FFmpeg, anything else is found from the
// content, libsndfile first and FFmpeg second. Empty bytes are an error.
std::unique_ptr<AudioSource> OpenAudioBytes(std::shared_ptr<const std::string> bytes,
                                            const std::string& name, const OpenAudioOptions& options);

// The file's own audio, for muxing rather than analysis: interleaved float frames at the file's
// rate and channel count, without OpenAudio's downmix, resampling or clamping (a player should
// hear the recording, not the analysis copy). Same dispatch, file checks and errors as
// OpenAudio; "-" is refused, as standard input is read once, by the analysis. A file with more
// than `max_channels` channels (0: no limit) comes back averaged to mono, at its rate: for
// consumers with a channel limit (AAC in MP4: 8), which would otherwise have to refuse it.
std::unique_ptr<FrameDecoder> OpenNativeAudio(const std::string& path, int max_channels = 0);

// Raw interleaved signed 16-bit little-endian PCM from `stream` (not owned) at
// options.raw_rate / raw_channels; what OpenAudio("-") uses on stdin. `name` is for errors.
std::unique_ptr<AudioSource> OpenRawPcm(std::FILE* stream, const std::string& name,
                                        const OpenAudioOptions& options);

// Reads `source` to the end. For clips (a 3 s GRID sentence is 48000 floats); stream long
// inputs with Read() instead.
std::vector<float> ReadAllSamples(AudioSource& source);


}  // namespace vox::audio
