// `voxface animate AUDIO [--model MODEL] [--soft] [--gain G] [--view 2d|3d [--yaw DEG]]
// [--size WxH] -o OUT [-o OUT ...]`: synthesised facial motion for new audio (TR-98-20 §2.3),
// written in every format asked for — point tracks, controls, Rhubarb cue files, a player page,
// a 3D head with morph targets, or a video of the model's reference face (warped, or its 3D
// head) with the audio muxed in. The motion is computed once for all outputs, and its controls
// once for those that read them. Written on the public API alone (include/voxface/voxface.hpp;
// docs/animate.md, docs/api.md).
#include <cctype>
#include <charconv>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "command.h"
#include "option_flags.h"
#include "batch.h"
#include "output_check.h"
#include "progress.h"
#include "voice_flags.h"
#include "voxface/voxface.hpp"

namespace vox::cli::animate_cmd {
namespace {

struct AnimateArgs {
  std::string input, model, view = "2d", size, transcript;
  std::vector<std::string> outputs;
  double yaw = 0;
  voxface::AnimateOptions options;
  BatchArgs batch;
  std::string format = "json";  // --format: a batch's outputs, as an -o file's extension
};

bool EndsWithNoCase(const std::string& path, const std::string& suffix) {
  std::string lower = path;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower.size() > suffix.size() && lower.ends_with(suffix);
}

// A name ending in ".3d.mp4" is the 3D head whatever --view says, so one run can write both
// previews (`-o a.mp4 -o a.3d.mp4`, as `make demo` does).
bool IsHeadVideo(const std::string& path) { return EndsWithNoCase(path, ".3d.mp4"); }

bool IsVideo(const std::string& path) { return EndsWithNoCase(path, ".mp4"); }

// "WxH" -> {W, H}; CLI11 has already checked the form (SizeValidator).
std::pair<int, int> ParseSize(const std::string& s) {
  if (s.empty()) return {0, 0};
  const std::size_t x = s.find_first_of("xX");
  int w = 0, h = 0;
  std::from_chars(s.data(), s.data() + x, w);
  std::from_chars(s.data() + x + 1, s.data() + s.size(), h);
  return {w, h};
}

// --batch: the model loaded once, every input to DIR/NAME.FORMAT (batch.h).
void RunAnimateBatch(const AnimateArgs& args) {
  const std::shared_ptr<const voxface::Exporter> exporter = voxface::FindExporter("x." + args.format);
  const voxface::Model model = args.model.empty() ? voxface::Model::Default() : voxface::Model::Load(args.model);
  const voxface::Animator animator(model, args.options);
  // Not a structured binding: clang 14 (the sanitizer build's) cannot capture one in a lambda.
  const std::pair<int, int> size = ParseSize(args.size);
  RunBatchCommand(args.batch, args.outputs.front(), args.format, "animate", [&](const std::string& in, const std::string& out) {
    voxface::ExportContext context{&model, in, IsHeadVideo(out) ? "3d" : args.view, 0, size.first, size.second};
    if (context.view == "3d") context.yaw_degrees = args.yaw;
    animator.AnimateFileTo(in, {{out, exporter, context}});
  });
}

void RunAnimate(const AnimateArgs& args) {
  if (!args.batch.list.empty()) return RunAnimateBatch(args);
  // Every output's format and folder first, so a typo in the last one costs nothing.
  std::vector<std::shared_ptr<const voxface::Exporter>> exporters;
  std::set<std::string> seen;
  for (const std::string& out : args.outputs) {
    exporters.push_back(voxface::FindExporter(out));
    CheckOutputPath(out, {args.input});
    if (!seen.insert(out).second) throw voxface::Error(out + ": given twice as an output");
  }
  voxface::AnimateOptions options = args.options;
  if (!args.transcript.empty()) options.transcript = ReadTranscript(args.transcript);
  const voxface::Model model = args.model.empty() ? voxface::Model::Default() : voxface::Model::Load(args.model);
  if (!args.transcript.empty() && !model.phonetic())
    throw voxface::UsageError("--transcript: " + (args.model.empty() ? std::string("the default model") : args.model) +
                              " has no phonetic stream to align (train --phonetic)");
  const voxface::Animator animator(model, options);
  ProgressDisplay progress;  // the analysis's and every output's (docs/animate.md "Progress")
  const auto [width, height] = ParseSize(args.size);
  std::vector<voxface::ExportOutput> outputs;
  for (std::size_t i = 0; i < args.outputs.size(); ++i) {
    voxface::ExportContext context{&model, args.input, args.view, 0, width, height};
    if (IsHeadVideo(args.outputs[i])) context.view = "3d";
    if (context.view == "3d") context.yaw_degrees = args.yaw;
    context.progress = progress.callback();
    outputs.push_back({args.outputs[i], exporters[i], context});
  }
  // Written as the motion is made where every format allows (an hour is never held whole).
  animator.AnimateFileTo(args.input, outputs, progress.callback());
}

RunFunction Setup(CLI::App* app) {
  auto args = std::make_shared<AnimateArgs>();
  app->add_option("audio", args->input, "Speech audio (WAV, FLAC, MP3, a video's sound, ...)");
  app->add_option("-o,--output", args->outputs,
                  "Repeatable; by extension: OUT.json / OUT.csv (points; the JSON with controls), OUT.controls.json / "
                  "OUT.controls.csv (ARKit, Live Link Face), OUT.visemes.csv (OVRLipSync visemes), OUT.tsv / .xml / "
                  ".rhubarb.json / .dat (Rhubarb's mouth cues), OUT.html (player), OUT.glb / OUT.gltf (3D head, "
                  "morph targets), OUT.mp4 (preview video; OUT.3d.mp4: the 3D head)")
      ->required()
      ->expected(1)
      ->allow_extra_args(false)  // `-o a.json speech.wav` still reads speech.wav as the audio
      ->take_all();
  app->add_option("--view", args->view, "The .mp4 outputs' picture: 2d (the warped photo) or 3d (the textured 3D head)")
      ->check(CLI::IsMember({"2d", "3d"}))
      ->capture_default_str();
  app->add_option("--yaw", args->yaw, "With the 3D head: turn it up to DEG degrees each way in a slow 8 s sway")
      ->check(CLI::Range(-60.0, 60.0))
      ->capture_default_str();
  app->add_option("--size", args->size,
                  "The .mp4 outputs' size WxH in pixels, both even, 16-7680 (default: the model's reference frame, "
                  "360x288 for the default model)")
      ->check(CLI::Validator(
          [](const std::string& s) -> std::string {
            const std::size_t x = s.find_first_of("xX");
            const auto number = [](const std::string& t, int& v) {
              const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
              return !t.empty() && r.ec == std::errc() && r.ptr == t.data() + t.size();
            };
            int w = 0, h = 0;
            if (x == std::string::npos || !number(s.substr(0, x), w) || !number(s.substr(x + 1), h))
              return "'" + s + "' is not WIDTHxHEIGHT (e.g. 640x480)";
            if (w < 16 || h < 16 || w > 7680 || h > 7680) return "'" + s + "': each side must be 16 to 7680 pixels";
            if (w % 2 != 0 || h % 2 != 0) return "'" + s + "': both sides must be even (H.264's 4:2:0 colour)";
            return "";
          },
          "WxH"));
  app->add_option("--model", args->model, "Model from voxface train (default: the embedded GRID speaker-1 model)");
  app->add_flag("--soft,!--hard", args->options.soft,
                "--soft (the default): the posterior-weighted trajectory (Voice Puppetry); --hard: eq. 3 "
                "through the Viterbi state path, as TR-98-20 synthesises");
  app->add_option("--velocity-weight", args->options.velocity_weight,
                  "Hold each frame's velocity this much more to its state's (eq. 3's velocity term), (0, 1000]")
      ->capture_default_str()
      ->check(FieldCheck(voxface::AnimateOptions{}, &voxface::AnimateOptions::velocity_weight,
                         voxface::CheckAnimateOptions));
  app->add_option("--gain", args->options.gain,
                  "Scale of the motion about the rest face (1 = as learned, 2 = twice as large), (0, 10]")
      ->capture_default_str()
      ->check(FieldCheck(voxface::AnimateOptions{}, &voxface::AnimateOptions::gain, voxface::CheckAnimateOptions));
  AddVoiceFlags(app, &args->options);
  app->add_option("--transcript", args->transcript,
                  "What the speech says (a text file): the phonetic stream aligns the audio to its words "
                  "instead of hearing free phones");
  app->add_flag("--running-normalization", args->options.running_normalization,
                "Normalise each frame's features by the audio so far (5 s memory), as live input must be, "
                "instead of by the whole recording's");
  // A flag that would change nothing is a command-line mistake, reported with the others: a turn
  // without a 3D head to turn, a picture or size without a video to draw.
  AddBatchFlags(app, &args->batch);
  app->add_option("--format", args->format,
                  "With --batch: what to write for each input, as an -o file's extension (json, csv, controls.csv, "
                  "tsv, glb, mp4, ...)")
      ->type_name("EXT")
      ->capture_default_str();
  app->parse_complete_callback([args, app] {
    if (args->input.empty() && args->batch.list.empty()) throw CLI::RequiredError("audio");
    CheckBatchArgs(args->batch, args->outputs, !args->input.empty());
    if (app->count("--format") && args->batch.list.empty())
      throw CLI::ValidationError("--format", "names a batch's outputs; without --batch the -o names say it");
    const std::vector<std::string> named =
        args->batch.list.empty() ? args->outputs : std::vector<std::string>{"x." + args->format};
    bool head = args->view == "3d", video = false;
    for (const std::string& out : named) {
      try {
        voxface::FindExporter(out);  // a name no exporter writes is a typo on the line
      } catch (const voxface::Error& e) {
        throw CLI::ValidationError(args->batch.list.empty() ? "--output" : "--format", e.what());
      }
      head = head || IsHeadVideo(out);
      video = video || IsVideo(out);
    }
    if (args->yaw != 0 && !head)
      throw CLI::ValidationError("--yaw", "turns the 3D head, so it needs --view 3d (or an OUT.3d.mp4 output)");
    if (args->view != "2d" && !video)
      throw CLI::ValidationError("--view", "chooses the picture of the .mp4 outputs, and no -o OUT.mp4 is given");
    if (!args->size.empty() && !video)
      throw CLI::ValidationError("--size", "sizes the .mp4 outputs, and no -o OUT.mp4 is given");
    if (!args->transcript.empty() && !args->options.phonetic)
      throw CLI::ValidationError("--transcript", "aligns the phonetic stream, which --no-phonetic leaves out");
  });
  return [args] { RunAnimate(*args); };
}

const CommandRegistrar kRegistrar({"animate", "Synthesise facial motion for new audio", Setup});

}  // namespace
}  // namespace vox::cli::animate_cmd
