// `voxface lipsync AUDIO [-f tsv|xml|json|dat] [-o OUT] [--extendedShapes GHX] [--datFrameRate 24]
// [--datUsePrestonBlair] [-q] [--machineReadable] [--consoleLevel L] [--logFile F --logLevel L]
// [-d dialog.txt] [-r R] [--threads N] [--version] [--model MODEL]`: Rhubarb Lip Sync 1.14's
// command line and output (voxface/lipsync.hpp), so a plugin that shells out to `rhubarb` can
// run voxface instead (or, unchanged, a link to voxface named `rhubarb`: rhubarb_link.h). The
// cues come from the motion voxface synthesises for the audio, not from phoneme rules
// (docs/lipsync.md). The run and its log sinks are rhubarb_session.h's, the link's too; a
// command-line mistake is voxface's usage error (exit 2), or with --machineReadable a JSON failure
// event with Rhubarb's exit status 1, so that every stderr line stays JSON.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "batch.h"
#include "command.h"
#include "rhubarb_link.h"
#include "rhubarb_session.h"
#include "voice_flags.h"
#include "voxface/lipsync.hpp"
#include "voxface/voxface.hpp"

namespace vox::cli::lipsync_cmd {
namespace {

struct LipsyncArgs {
  RhubarbJob job;
  BatchArgs batch;  // --batch LIST -o DIR: voxface's, not Rhubarb's
  // As typed, checked after parsing (so that --machineReadable can report a mistake as JSON).
  std::string format = "tsv", dat_frame_rate = "24", threads, console_level, log_level, recognizer = "pocketSphinx";
  std::vector<std::string> extras;   // what CLI11 did not recognise
  std::optional<std::string> error;  // a command-line mistake, for the JSON failure event
};

// Everything Rhubarb's parser refuses, into args.job; throws naming the flag.
void ReadFlags(LipsyncArgs& a) {
  if (!a.extras.empty()) throw voxface::Error("The following arguments were not expected: " + a.extras.front());
  if (a.job.input.empty() && a.batch.list.empty()) throw voxface::Error("input is required (the speech audio)");
  const std::string format = AsciiLower(a.format);
  if (format != "tsv" && format != "xml" && format != "json" && format != "dat")
    throw voxface::Error("--exportFormat: " + NotARhubarbValue(a.format, "ExportFormat", "tsv, xml, json or dat"));
  a.job.options.format = format;
  const std::string r = AsciiLower(a.recognizer);
  if (r != "pocketsphinx" && r != "phonetic")
    throw voxface::Error("--recognizer: " + NotARhubarbValue(a.recognizer, "RecognizerType", "pocketSphinx or phonetic"));
  const auto level = [](const std::string& flag, const std::string& text, RhubarbLevel& out) {
    if (text.empty()) return;
    const auto l = ParseRhubarbLevel(text);
    if (!l) throw voxface::Error(flag + ": " + NotARhubarbValue(text, "Level", "Trace, Debug, Info, Warn, Error or Fatal"));
    out = *l;
  };
  level("--consoleLevel", a.console_level, a.job.console_level);
  level("--logLevel", a.log_level, a.job.log_level);
  const auto number = [](const std::string& flag, const std::string& text, auto parse) {
    std::size_t used = 0;
    try {
      const auto n = parse(text, &used);
      if (used == text.size()) return n;
    } catch (const std::exception&) {
    }
    throw voxface::Error(fmt::format("{}: '{}' is not a number", flag, text));
  };
  a.job.options.dat_frame_rate =
      number("--datFrameRate", a.dat_frame_rate, [](const std::string& t, std::size_t* u) { return std::stod(t, u); });
  if (!a.threads.empty())
    a.job.threads = number("--threads", a.threads, [](const std::string& t, std::size_t* u) { return std::stoi(t, u); });
}

// The checks Rhubarb makes once its sinks are up (RhubarbSession::Run makes them again): here a
// usage error like any voxface command's.
void CheckValues(const RhubarbJob& job) {
  if (job.threads && *job.threads < 1) throw voxface::Error("--threads: Thread count must be 1 or higher.");
  try {
    voxface::CheckLipsyncOptions(job.options);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    throw voxface::Error((what.find("Frame rate") == 0 ? "--datFrameRate: " : "--extendedShapes: ") + what);
  }
}

// --batch: the model loaded once, every input's cues to DIR/NAME.FORMAT (batch.h).
void RunLipsyncBatch(const LipsyncArgs& a) {
  const RhubarbJob& job = a.job;
  voxface::CheckLipsyncOptions(job.options);
  const voxface::Model model = job.model.empty() ? voxface::Model::Default() : voxface::Model::Load(job.model);
  const voxface::Animator animator(model, job.animate);
  RunBatchCommand(a.batch, job.output, job.options.format, "lipsync", [&](const std::string& in, const std::string& out) {
    voxface::WriteLipsyncFile(animator.AnimateFile(in), in, job.options, out);
  });
}

void RunLipsync(const LipsyncArgs& a) {
  if (!a.batch.list.empty()) return RunLipsyncBatch(a);
  if (a.error) {
    voxface::LipsyncEvents(std::cerr).Failure(InvalidCommandLine(*a.error));
    throw AlreadyReported(*a.error);
  }
  RhubarbJob job = a.job;
  // voxface's global flags: -q is Rhubarb's -q, -v shows the debug entries.
  if (voxface::GetLogLevel() == voxface::LogLevel::kQuiet) job.quiet = true;
  if (voxface::GetLogLevel() == voxface::LogLevel::kDebug && a.console_level.empty())
    job.console_level = RhubarbLevel::kDebug;
  RhubarbSession session(job, RhubarbCaller::kVoxface);
  try {
    session.Run();
  } catch (const std::exception& e) {
    // Reported as JSON already; a plain failure is main's one "voxface: error:" line.
    if (job.machine_readable) throw AlreadyReported(e.what());
    throw;
  }
}

RunFunction Setup(CLI::App* app) {
  auto a = std::make_shared<LipsyncArgs>();
  RhubarbJob& job = a->job;
  app->add_option("input", job.input, "Speech audio (WAV, Ogg, FLAC, MP3, a video's sound, ...)")->type_name("FILE");
  app->add_option("-o,--output", job.output, "Output file (default: standard output); written whole or not at all")
      ->type_name("FILE");
  app->add_option("-f,--exportFormat", a->format, "tsv, xml, json or dat (Moho / OpenToonz switch data)")
      ->type_name("FORMAT")
      ->capture_default_str();
  app->add_option("--extendedShapes", job.options.extended_shapes,
                  "Extended shapes to use besides A-F: any of G, H, X (\"\" = the basic six)")
      ->type_name("SHAPES")
      ->capture_default_str();
  app->add_option("--datFrameRate", a->dat_frame_rate, "Frame rate of DAT output, 24-100")
      ->type_name("NUMBER")
      ->capture_default_str();
  app->add_flag("--datUsePrestonBlair", job.options.dat_use_preston_blair,
                "DAT: Preston Blair names (MBP, etc, E, AI, O, U, FV, L, rest) instead of letters");
  app->add_flag("-q,--quiet", job.quiet, "Only log entries at --consoleLevel and above on stderr (no progress)");
  app->add_flag("--machineReadable", job.machine_readable,
                "Every stderr line a JSON event, Rhubarb's: start, progress, success, failure, log");
  app->add_option("--consoleLevel", a->console_level,
                  "Least level of the log entries on stderr: Trace, Debug, Info, Warn, Error (the default), Fatal")
      ->type_name("LEVEL");
  app->add_option("--logFile", job.log_file, "Also write the log entries to this file, as they come")->type_name("FILE");
  app->add_option("--logLevel", a->log_level, "Least level of the log file's entries (default Debug)")->type_name("LEVEL");
  app->add_option("-d,--dialogFile", job.dialog,
                  "What the speech says (a text file, as Rhubarb's): the phonetic stream aligns the audio to its "
                  "words (an empty file: no dialog)")
      ->type_name("FILE");
  app->add_option("-r,--recognizer", a->recognizer,
                  "pocketSphinx or phonetic: checked, as Rhubarb does; voxface hears the voice itself")
      ->type_name("NAME")
      ->capture_default_str();
  app->add_option("--threads", a->threads, "Checked (1 or more), as Rhubarb does; voxface sizes its own threads")
      ->type_name("NUMBER");
  app->set_version_flag("--version", "\nRhubarb Lip Sync version 1.14.0\nvoxface " + voxface::Version() +
                                         ": Rhubarb Lip Sync 1.14's command line, mouth cues from voice-driven "
                                         "facial motion\n");
  app->add_option("--model", job.model, "Model from voxface train (default: the embedded GRID speaker-1 model)")
      ->type_name("FILE");
  AddVoiceFlags(app, &job.animate);
  AddBatchFlags(app, &a->batch);
  app->allow_extras();
  // Rhubarb's option values are checked once parsed: a wrong one is a usage error (exit 2), or
  // under --machineReadable a JSON failure event (the parser's mistakes) or the run's (the
  // checks Rhubarb makes after setting up its sinks, which reach the log file too).
  app->parse_complete_callback([a, app] {
    a->extras = app->remaining();
    try {
      ReadFlags(*a);
    } catch (const std::exception& e) {
      if (!a->job.machine_readable) throw CLI::ValidationError(e.what());
      a->error = e.what();
      return;
    }
    if (a->job.machine_readable) return;
    if (!a->batch.list.empty()) {
      if (a->job.output.empty()) throw CLI::ValidationError("--batch", "writes into one folder: give it as -o DIR");
      if (!a->job.dialog.empty())
        throw CLI::ValidationError("--dialogFile", "is one recording's words; a --batch has many recordings");
      if (!a->job.log_file.empty()) throw CLI::ValidationError("--logFile", "is one run's log; not with --batch");
    }
    CheckBatchArgs(a->batch, a->batch.list.empty() ? std::vector<std::string>{} : std::vector<std::string>{a->job.output},
                   !a->job.input.empty());
    try {
      CheckValues(a->job);
    } catch (const std::exception& e) {
      throw CLI::ValidationError(e.what());
    }
  });
  return [a] { RunLipsync(*a); };
}

const CommandRegistrar kRegistrar({"lipsync", "Rhubarb-compatible mouth cues (A-H, X) for dialogue audio", Setup});

}  // namespace
}  // namespace vox::cli::lipsync_cmd
