// `voxface live [--input -|FILE|DEVICE:NAME] [--format s16le|f32le --rate R --channels C]
// [--realtime] [--lag L] [-o FILE] [--osc HOST:PORT] | --serve PORT`: a voice animated as it
// arrives (issue 24; docs/live.md). Each frame leaves as one JSON line the moment it is final (its
// look-ahead printed at the start), and over VMC-protocol OSC to an avatar app; --serve instead
// serves the live page, which streams the browser's microphone. On the public API alone
// (voxface.hpp's Stream, live.hpp's inputs and transports).
#include <atomic>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "command.h"
#include "option_flags.h"
#include "output_check.h"
#include "voice_flags.h"
#include "voxface/live.hpp"
#include "voxface/voxface.hpp"

namespace vox::cli::live_cmd {
namespace {

struct LiveArgs {
  std::string input = "-", model, output = "-", format = "s16le", osc, osc_map;
  int rate = 16000, channels = 1, serve = -1;
  bool realtime = false, vrm_presets = true;
  voxface::StreamOptions stream;
  voxface::AnimateOptions options;
};

// --osc-map FILE: one "ARKIT_NAME AVATAR_NAME" per line (AVATAR_NAME "-": not sent), # comments.
std::map<std::string, std::string> ReadOscMap(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw voxface::Error(path + ": cannot read the --osc-map file");
  std::map<std::string, std::string> map;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string from, to, extra;
    if (!(words >> from)) continue;
    if (!(words >> to) || (words >> extra))
      throw voxface::Error(path + ":" + std::to_string(number) + ": expected 'ARKIT_NAME AVATAR_NAME'");
    map[from] = to == "-" ? "" : to;
  }
  return map;
}

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }

// --serve: the live page's server until Ctrl-C; each browser its own stream.
void Serve(const voxface::Animator& animator, const LiveArgs& a) {
  voxface::live::ServerOptions o;
  o.port = a.serve;
  o.stream = a.stream;
  voxface::live::Server server(animator, o);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  voxface::Log(voxface::LogLevel::kInfo,
               "live: serving http://127.0.0.1:" + std::to_string(server.port()) + "/ (Ctrl-C to stop)");
  server.Run([] { return g_stop.load(); });
}

// One line out, flushed at once (a live reader waits for it); throws naming where it went.
void WriteLine(std::FILE* out, const std::string& text, const std::string& output) {
  if (std::fwrite(text.data(), 1, text.size(), out) != text.size() || std::fputc('\n', out) == EOF ||
      std::fflush(out) != 0)
    throw voxface::Error((output == "-" ? std::string("<stdout>") : output) + ": cannot write");
}

void RunLive(const LiveArgs& a) {
  const voxface::Model model = a.model.empty() ? voxface::Model::Default() : voxface::Model::Load(a.model);
  const voxface::Animator animator(model, a.options);
  if (a.serve >= 0) return Serve(animator, a);
  if (a.output != "-") CheckOutputPath(a.output, {a.input});
  voxface::live::PcmFormat format{voxface::live::ParseEncoding(a.format), a.rate, a.channels};
  auto input = voxface::live::AudioInput::Open(a.input, {a.realtime}, format);
  voxface::StreamOptions so = a.stream;
  so.keep_motion = false;  // memory flat however long it runs
  so.name = input->name();
  std::FILE* out = stdout;
  std::optional<voxface::live::VmcSender> vmc;
  bool warned = false;
  voxface::Stream stream = animator.Start(input->sample_rate(), input->channels(), [&](const voxface::Frame& f) {
    WriteLine(out, voxface::live::FrameJson(f, voxface::live::Clock::Seconds()), a.output);
    if (vmc && !vmc->Send(f) && !warned) {
      voxface::Log(voxface::LogLevel::kInfo, "live: --osc " + vmc->last_error() + " (still trying)");
      warned = true;
    }
  }, so);
  const voxface::live::StreamInfo info = voxface::live::Describe(animator, stream);
  if (!a.osc.empty()) {
    voxface::live::VmcOptions vo;
    if (!a.osc_map.empty()) vo.rename = ReadOscMap(a.osc_map);
    vo.vrm_presets = a.vrm_presets;
    vmc.emplace(a.osc, info, vo);
  }
  if (a.output != "-") {
    out = std::fopen(a.output.c_str(), "wb");
    if (!out) throw voxface::Error(a.output + ": cannot create the output file");
  }
  voxface::Log(voxface::LogLevel::kInfo,
               "live: " + input->name() + " at " + std::to_string(input->sample_rate()) + " Hz, " +
                   std::to_string(input->channels()) + " channel(s); look-ahead " +
                   std::to_string(static_cast<int>(std::lround(info.lookahead_seconds * 1000))) + " ms (lag " +
                   std::to_string(a.stream.lag) + " frame(s))");
  try {
    WriteLine(out, voxface::live::HeaderJson(info), a.output);
    // 10 ms pieces: a frame is never held back by the read size.
    const std::size_t piece = static_cast<std::size_t>(std::max(1, input->sample_rate() / 100));
    std::vector<float> buffer(piece * static_cast<std::size_t>(input->channels()));
    while (const std::size_t n = input->Read(buffer.data(), piece))
      stream.Push(buffer.data(), n * static_cast<std::size_t>(input->channels()));
    stream.Finish();
    if (out != stdout && std::fclose(out) != 0) throw voxface::Error(a.output + ": cannot write");
  } catch (...) {
    // A failed run leaves no partial file (what went to stdout is gone already).
    if (out != stdout) {
      std::fclose(out);
      std::filesystem::remove(a.output);
    }
    throw;
  }
}

RunFunction Setup(CLI::App* app) {
  auto a = std::make_shared<LiveArgs>();
  app->add_option("--input", a->input,
                  "Where the audio comes from: - (raw PCM on stdin, see --format), a file (any audio or video), or "
                  "a capture device DEVICE:NAME through FFmpeg (alsa:default, pulse:default)")
      ->capture_default_str();
  app->add_option("--format", a->format, "Raw PCM encoding on stdin: s16le or f32le (interleaved, little-endian)")
      ->check(CLI::IsMember({"s16le", "f32le"}))
      ->capture_default_str();
  app->add_option("--rate", a->rate, "Raw PCM sample rate on stdin, Hz")->check(CLI::Range(1, 384000))->capture_default_str();
  app->add_option("--channels", a->channels, "Raw PCM channels on stdin (interleaved; downmixed)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app->add_flag("--realtime", a->realtime,
                "Read a file no faster than real time, as if it were being recorded (a stand-in for a microphone)");
  app->add_option("--lag", a->stream.lag,
                  "Frames the decoder looks past a frame before it leaves: 1 keeps the look-ahead under 120 ms; "
                  "more frames follow the offline result more closely (docs/live.md)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  app->add_option("-o,--output", a->output, "Where the JSON lines go: - (stdout) or a file")->capture_default_str();
  app->add_option("--osc", a->osc,
                  "Also send each frame's blendshapes as VMC-protocol OSC to HOST:PORT (VSeeFace, VNyan, Warudo: "
                  "a Performer listens on 39540)")
      ->check(CLI::Validator(
          [](const std::string& s) -> std::string {
            const auto colon = s.rfind(':');
            int port = 0;
            const char* end = s.data() + s.size();
            const auto r = colon == std::string::npos ? std::from_chars_result{s.data(), std::errc::invalid_argument}
                                                      : std::from_chars(s.data() + colon + 1, end, port);
            if (colon == std::string::npos || colon == 0 || r.ec != std::errc() || r.ptr != end || port < 1 || port > 65535)
              return "'" + s + "' is not HOST:PORT with a port 1-65535 (e.g. 127.0.0.1:39540)";
            return "";
          },
          "HOST:PORT"));
  app->add_option("--osc-map", a->osc_map,
                  "A file of 'ARKIT_NAME AVATAR_NAME' lines renaming blendshapes for the avatar (- drops one)")
      ->needs("--osc");
  app->add_flag("!--no-vrm-presets", a->vrm_presets,
                "With --osc: leave out VRM's mouth presets A I U E O (sent from the visemes by default)")
      ->needs("--osc");
  app->add_option("--serve", a->serve,
                  "Serve the live page on http://127.0.0.1:PORT/ instead: the browser streams its microphone and "
                  "draws the face (0: any free port)")
      ->check(CLI::Range(0, 65535))
      ->excludes("--input")
      ->excludes("--osc")
      ->excludes("--realtime")
      ->excludes("--output");
  app->add_option("--model", a->model, "Model from voxface train (default: the embedded GRID speaker-1 model)");
  app->add_flag("--soft,!--hard", a->options.soft,
                "--soft (the default): the posterior-weighted trajectory; --hard: eq. 3 through the fixed-lag "
                "Viterbi path");
  app->add_option("--gain", a->options.gain, "Scale of the motion about the rest face, (0, 10]")
      ->capture_default_str()
      ->check(FieldCheck(voxface::AnimateOptions{}, &voxface::AnimateOptions::gain, voxface::CheckAnimateOptions));
  app->add_option("--warp", a->options.warp,
                  "Scale every frequency of the voice by this before analysis (VTLN; below 1 for a higher voice "
                  "than the model's speaker; an adapted model's own otherwise)")
      ->check(FieldCheck(voxface::AnimateOptions{}, &voxface::AnimateOptions::warp, voxface::CheckAnimateOptions))
      ->capture_default_str();
  return [a] { RunLive(*a); };
}

const CommandRegistrar kRegistrar({"live", "Animate a voice as it arrives (stdin, a file, a microphone)", Setup});

}  // namespace
}  // namespace vox::cli::live_cmd
