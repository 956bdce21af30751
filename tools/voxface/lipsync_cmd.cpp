// `voxface lipsync AUDIO [-f tsv|xml|json|dat] [-o OUT] [--extendedShapes GHX] [--datFrameRate 24]
// [--datUsePrestonBlair] [-q] [--machineReadable] [-d dialog.txt] [--model MODEL]`: Rhubarb Lip
// Sync 1.14's command line and output (voxface/lipsync.hpp), so a plugin that shells out to
// `rhubarb` can run voxface instead (or a link to voxface named `rhubarb`, main.cpp). The cues
// come from the motion voxface synthesises for the audio, not from phoneme rules (docs/lipsync.md).
#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "output_check.h"
#include "voice_flags.h"
#include "voxface/lipsync.hpp"
#include "voxface/voxface.hpp"

namespace vox::cli {
namespace {

struct LipsyncArgs {
  std::string input, output, model, dialog, recognizer = "pocketSphinx";
  voxface::LipsyncOptions options;
  bool quiet = false, machine_readable = false;
  voxface::AnimateOptions animate;  // --warp / --adapt (docs/animate.md "Another voice")
  int threads = 0;
  std::string console_level = "error";
};

void Write(const LipsyncArgs& a, const voxface::Motion& motion) {
  if (!a.output.empty()) return voxface::WriteLipsyncFile(motion, a.input, a.options, a.output);
  voxface::WriteLipsync(motion, a.input, a.options, std::cout);
  std::cout.flush();
}

void RunLipsync(const LipsyncArgs& a) {
  std::unique_ptr<voxface::LipsyncEvents> events;
  if (a.machine_readable) {
    events = std::make_unique<voxface::LipsyncEvents>(std::cerr);
    events->Start(a.input);
  }
  try {
    CheckOutputPath(a.output, {a.input});
    if (a.quiet || a.machine_readable) voxface::SetLogLevel(voxface::LogLevel::kQuiet);
    voxface::AnimateOptions animate = a.animate;
    if (!a.dialog.empty()) animate.transcript = ReadTranscript(a.dialog);
    if (events) events->Progress(0);
    const voxface::Model model = a.model.empty() ? voxface::Model::Default() : voxface::Model::Load(a.model);
    const voxface::Motion motion = voxface::Animator(model, animate).AnimateFile(a.input);
    if (events) events->Progress(1);
    Write(a, motion);
    if (events) events->Success();
  } catch (const std::exception& e) {
    if (!events) throw;
    // Every stderr line stays JSON for the listening application.
    events->Failure(e.what());
    throw AlreadyReported(e.what());
  }
}

RunFunction Setup(CLI::App* app) {
  auto a = std::make_shared<LipsyncArgs>();
  app->add_option("input", a->input, "Speech audio (WAV, Ogg, FLAC, MP3, a video's sound, ...)")->required();
  app->add_option("-o,--output", a->output, "Output file (default: standard output)");
  app->add_option("-f,--exportFormat", a->options.format, "tsv, xml, json or dat (Moho / OpenToonz switch data)")
      ->capture_default_str();
  app->add_option("--extendedShapes", a->options.extended_shapes,
                  "Extended shapes to use besides A-F: any of G, H, X (\"\" = the basic six)")
      ->capture_default_str();
  app->add_option("--datFrameRate", a->options.dat_frame_rate, "Frame rate of DAT output, 24-100")
      ->capture_default_str();
  app->add_flag("--datUsePrestonBlair", a->options.dat_use_preston_blair,
                "DAT: Preston Blair names (MBP, etc, E, AI, O, U, FV, L, rest) instead of letters");
  app->add_flag("-q,--quiet", a->quiet, "No progress or log output on stderr");
  app->add_flag("--machineReadable", a->machine_readable, "Progress and result as JSON lines on stderr (Rhubarb's)");
  app->add_option("-d,--dialogFile", a->dialog,
                  "What the speech says (a text file, as Rhubarb's): the phonetic stream aligns the audio to its "
                  "words");
  app->add_option("-r,--recognizer", a->recognizer, "Accepted for Rhubarb compatibility (pocketSphinx, phonetic)")
      ->check(CLI::IsMember({"pocketSphinx", "phonetic"}));
  app->add_option("--threads", a->threads, "Accepted for Rhubarb compatibility (voxface runs one utterance)");
  app->add_option("--consoleLevel", a->console_level, "Accepted for Rhubarb compatibility");
  app->add_option("--model", a->model, "Model from voxface train (default: the embedded GRID speaker-1 model)");
  AddVoiceFlags(app, &a->animate);
  // Rhubarb's option values are checked while parsing: a wrong one is a usage error (exit 2).
  app->parse_complete_callback([a] {
    try {
      voxface::CheckLipsyncOptions(a->options);
    } catch (const std::exception& e) {
      throw CLI::ValidationError(e.what());
    }
  });
  return [a] { RunLipsync(*a); };
}

const CommandRegistrar kRegistrar({"lipsync", "Rhubarb-compatible mouth cues (A-H, X) for dialogue audio", Setup});

}  // namespace
}  // namespace vox::cli
