// libvoxface_live: a voice animated as it arrives, for avatar apps and the browser (issue 24;
// docs/live.md). Built on the public API only (voxface.hpp's Stream): where live audio comes from
// (raw PCM on a pipe, a file paced in real time, a capture device through FFmpeg's libavdevice),
// how each final frame goes out (one JSON line, VMC-protocol OSC for VSeeFace / VNyan / Warudo),
// and a local web server whose page streams the browser's microphone and draws the face.
//
//   auto input = voxface::live::AudioInput::Open("alsa:default", {});
//   voxface::Stream stream = animator.Start(input->sample_rate(), input->channels(), [&](const voxface::Frame& f) {
//     std::cout << voxface::live::FrameJson(f, voxface::live::Clock::Seconds()) << '\n';
//   });
//   std::vector<float> buffer(1024 * input->channels());
//   while (std::size_t n = input->Read(buffer.data(), 1024)) stream.Push(buffer.data(), n * input->channels());
//   stream.Finish();
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "voxface/voxface.hpp"

namespace voxface::live {

// Seconds on a steady clock since the process first asked: the `emitted_at` of frames.
struct VOXFACE_API Clock {
  static double Seconds();
};

// What a stream's JSON lines describe, written once before its frames (HeaderJson).
struct StreamInfo {
  FrameRate fps;
  double lookahead_seconds = 0;
  std::vector<std::string> point_names;      // P, the order of a frame's points
  std::vector<std::string> blendshape_names;  // ARKit's 52
  std::vector<std::string> viseme_names;      // the 15 visemes
};
// The names of the controls every frame carries (the same lists as Motion's).
VOXFACE_API StreamInfo Describe(const Animator& animator, const Stream& stream);

// {"voxface_live": 1, "fps": ..., "lookahead_ms": ..., "points": [names], "blendshapes": [names],
// "visemes": [names]}: one line, no newline.
VOXFACE_API std::string HeaderJson(const StreamInfo& info);
// {"frame", "time", "emitted_at", "state", "confidence", "points": [[x, y], ...], "blendshapes":
// [52 values], "visemes": [15], "mouth_shape": "A", "opening", "voicing"}: one line, no newline,
// numbers rounded to 5 significant digits (a pixel's 1/1000 at 68 points).
VOXFACE_API std::string FrameJson(const Frame& frame, double emitted_at);

// Raw PCM as `voxface live` reads it from stdin: its encoding, rate and channels.
struct PcmFormat {
  enum class Encoding { kS16le, kF32le };
  Encoding encoding = Encoding::kS16le;
  int sample_rate = 16000;
  int channels = 1;
};
// "s16le" / "f32le"; throws UsageError otherwise.
VOXFACE_API PcmFormat::Encoding ParseEncoding(const std::string& name);

struct AudioInputOptions {
  // For a file: deliver its samples no faster than real time (as if it were being recorded),
  // so a file stands in for a microphone; false reads it as fast as it decodes.
  bool realtime = false;
};

// Live audio, read in pieces: interleaved floats at full scale 1.0.
class VOXFACE_API AudioInput {
 public:
  virtual ~AudioInput();
  // "-" or "": raw PCM on stdin in `format`; "DEVICE:NAME" for a capture device through
  // libavdevice ("alsa:default", "pulse:default", "lavfi:sine=f=220:d=2" for a generated one);
  // anything else a file FFmpeg decodes. Throws Error naming the input when it cannot be opened.
  static std::unique_ptr<AudioInput> Open(const std::string& spec, const AudioInputOptions& options,
                                          const PcmFormat& format = {});
  virtual int sample_rate() const = 0;
  virtual int channels() const = 0;
  virtual const std::string& name() const = 0;
  // Up to `max_frames` frames (samples per channel) into `out` (max_frames x channels floats),
  // waiting for them if need be; 0 at the end of the input. A truncated last frame (a stream
  // that stops mid-sample) is dropped. Throws Error naming the input on a read or decode error.
  virtual std::size_t Read(float* out, std::size_t max_frames) = 0;
};

struct VmcOptions {
  // Blendshapes sent under another name (ARKit's own otherwise: the perfect-sync avatars'
  // convention); one mapped to "" is not sent. VMC names are the avatar's own, so the mapping is
  // the user's (`voxface live --osc-map FILE`).
  std::map<std::string, std::string> rename;
  // Also VRM's five mouth presets A I U E O, from the visemes aa, ih, ou, E, oh: what an avatar
  // without perfect sync reads.
  bool vrm_presets = true;
};

// VMC protocol over UDP (OSC; what VSeeFace, VNyan and Warudo receive, docs/live.md): per frame,
// one bundle of /VMC/Ext/OK, /VMC/Ext/T (the frame's time), /VMC/Ext/Blend/Val (name, value) for
// each blendshape (and preset), then /VMC/Ext/Blend/Apply.
class VOXFACE_API VmcSender {
 public:
  // "HOST:PORT" (a Performer such as VSeeFace listens on 39540, a Marionette on 39539). Throws
  // UsageError on a bad address or a rename of a name that is no blendshape.
  VmcSender(const std::string& address, const StreamInfo& info, const VmcOptions& options = {});
  ~VmcSender();
  VmcSender(const VmcSender&) = delete;
  VmcSender& operator=(const VmcSender&) = delete;
  // Sends the frame's blendshapes; false when the datagram could not be sent (last_error() says
  // why): a receiver that is not running yet is no reason to stop a live stream.
  bool Send(const Frame& frame);
  const std::string& last_error() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct ServerOptions {
  int port = 8765;                // on 127.0.0.1 only: the page streams a microphone
  StreamOptions stream;           // each client's stream
  std::string address = "127.0.0.1";
};

// HTTP + WebSocket on localhost (Boost.Beast): GET / serves the live page, which captures the
// browser's microphone, streams its PCM over a WebSocket, and draws the model's reference face
// warped by the frames that come back, with the measured round-trip latency on screen. Each
// client gets its own Stream; a client that disconnects ends only its own.
class VOXFACE_API Server {
 public:
  Server(const Animator& animator, const ServerOptions& options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;
  // The port listened on (the one asked for, or the one the system chose for 0).
  int port() const;
  // Serves until Stop() (from any thread, or a signal handler's flag polled by `stop`).
  void Run(const std::function<bool()>& stop = {});
  void Stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace voxface::live
