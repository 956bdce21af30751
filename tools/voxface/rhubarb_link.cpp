// Rhubarb Lip Sync 1.14's command line under its own name (rhubarb_link.h). Parsed as TCLAP
// parses Rhubarb's (rhubarb/src/rhubarb/main.cpp, read in the stored source): options in any
// order around the one input file; a flag's value in the next argument or after a space in the
// same one (TCLAP's delimiter is ' '); no abbreviations, each option once; enumeration values in
// any case ("json", "Fatal"). Its mistakes are reported before any sink is set up (a plain line,
// or a JSON failure event with --machineReadable) and exit 1; value checks Rhubarb makes after
// setting up its sinks (--threads, --extendedShapes, --datFrameRate) go through them, the log file
// included (RhubarbSession::Run).
#include "rhubarb_link.h"

#include <cstdio>
#include <exception>
#include <iostream>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "rhubarb_session.h"
#include "voxface/lipsync.hpp"
#include "voxface/voxface.hpp"

namespace vox::cli {
namespace {

// Rhubarb's options with its help texts (voxface's notes after them).
struct Option {
  std::string_view short_name, long_name;  // "o", "output"; "" for none
  std::string_view value;                  // "" for a switch
  std::string_view help;
};
constexpr Option kOptions[] = {
    {"o", "output", "string", "The output file path (default: standard output). Written whole or not at all."},
    {"", "logLevel", "level", "The minimum log level that will be written to the log file (default Debug)."},
    {"", "logFile", "string", "The log file path."},
    {"", "consoleLevel", "level", "The minimum log level that will be printed on the console (stderr; default Error)."},
    {"", "machineReadable", "", "Formats all output to stderr in a structured JSON format."},
    {"q", "quiet", "", "Suppresses all output to stderr except for warnings and error messages."},
    {"", "threads", "number", "The maximum number of worker threads to use (checked; voxface sizes its own)."},
    {"", "extendedShapes", "string", "All extended, optional shapes to use (default GHX; \"\" for none)."},
    {"d", "dialogFile", "string", "A file containing the text of the dialog (aligned to the audio)."},
    {"", "datUsePrestonBlair", "", "Only for dat exporter: uses the Preston Blair mouth shape names."},
    {"", "datFrameRate", "number", "Only for dat exporter: the desired frame rate (24 to 100, default 24)."},
    {"f", "exportFormat", "tsv|xml|json|dat", "The export format (default tsv)."},
    {"r", "recognizer", "pocketSphinx|phonetic", "The dialog recognizer (accepted; voxface hears the voice itself)."},
    {"", "version", "", "Displays version information and exits."},
    {"h", "help", "", "Displays usage information and exits."},
};
constexpr std::string_view kLevels = "Trace, Debug, Info, Warn, Error or Fatal";

// A command-line mistake: reported before the sinks, exit 1.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

RhubarbLevel Level(const std::string& value) {
  if (const auto level = ParseRhubarbLevel(value)) return *level;
  throw UsageError(NotARhubarbValue(value, "Level", kLevels));
}

// TCLAP reads a number with operator>>, refusing text around it ("4x", "4 5").
template <typename T>
T Number(std::string_view flag, const std::string& value) {
  std::size_t used = 0;
  T n{};
  try {
    if constexpr (std::is_same_v<T, int>) n = std::stoi(value, &used);
    else n = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size()) throw UsageError(fmt::format("--{}: '{}' is not a number", flag, value));
  return n;
}

struct Parsed {
  RhubarbJob job;
  bool help = false, version = false;
};

void Apply(std::string_view name, const std::string& value, RhubarbJob& job) {
  if (name == "output") job.output = value;
  else if (name == "logLevel") job.log_level = Level(value);
  else if (name == "logFile") job.log_file = value;
  else if (name == "consoleLevel") job.console_level = Level(value);
  else if (name == "threads") job.threads = Number<int>(name, value);
  // Spine's plugin passes the two characters "" for no extended shapes (a Windows command line's
  // empty argument): read as none, as Rhubarb reads them on Windows.
  else if (name == "extendedShapes") job.options.extended_shapes = value == "\"\"" ? "" : value;
  else if (name == "dialogFile") job.dialog = value;
  else if (name == "datFrameRate") job.options.dat_frame_rate = Number<double>(name, value);
  else if (name == "exportFormat") {
    const std::string format = AsciiLower(value);
    if (format != "tsv" && format != "xml" && format != "json" && format != "dat")
      throw UsageError(NotARhubarbValue(value, "ExportFormat", "tsv, xml, json or dat"));
    job.options.format = format;
  } else if (name == "recognizer") {
    const std::string r = AsciiLower(value);
    if (r != "pocketsphinx" && r != "phonetic")
      throw UsageError(NotARhubarbValue(value, "RecognizerType", "pocketSphinx or phonetic"));
  }
}

Parsed Parse(const std::vector<std::string>& args) {
  Parsed p;
  std::set<std::string_view> given;
  bool positional_only = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (!positional_only && arg == "--") {
      positional_only = true;
      continue;
    }
    if (positional_only || arg.size() < 2 || arg[0] != '-') {
      if (!p.job.input.empty())
        throw UsageError(fmt::format("'{}': one input file only ('{}' is the first)", arg, p.job.input));
      p.job.input = arg;
      continue;
    }
    // TCLAP's delimiter: "-r pocketSphinx" in one argument is the flag and its value.
    std::string flag = arg, value;
    bool inline_value = false;
    if (const std::size_t space = arg.find(' '); space != std::string::npos && space > 1) {
      flag = arg.substr(0, space);
      value = arg.substr(space + 1);
      inline_value = true;
    }
    const Option* option = nullptr;
    for (const Option& o : kOptions)
      if ((!o.short_name.empty() && flag == fmt::format("-{}", o.short_name)) || flag == fmt::format("--{}", o.long_name))
        option = &o;
    if (option == nullptr) throw UsageError(fmt::format("{} is not a Rhubarb Lip Sync option", flag));
    if (!given.insert(option->long_name).second)
      throw UsageError(fmt::format("--{} is given more than once", option->long_name));
    if (option->value.empty()) {
      if (inline_value) throw UsageError(fmt::format("--{} takes no value", option->long_name));
      const std::string_view name = option->long_name;
      // --help and --version act where they stand, as TCLAP's visitors do.
      if (name == "help" || name == "version") {
        (name == "help" ? p.help : p.version) = true;
        return p;
      }
      if (name == "quiet") p.job.quiet = true;
      if (name == "machineReadable") p.job.machine_readable = true;
      if (name == "datUsePrestonBlair") p.job.options.dat_use_preston_blair = true;
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= args.size()) throw UsageError(fmt::format("--{} needs a value", option->long_name));
      value = args[++i];  // whatever it is, as TCLAP takes it
    }
    Apply(option->long_name, value, p.job);
  }
  if (p.job.input.empty()) throw UsageError("the input file is missing");
  return p;
}

void PrintHelp() {
  std::string text = fmt::format(
      "\nRhubarb Lip Sync {} command line, run by voxface {}: mouth cues from voice-driven facial motion\n"
      "(docs/lipsync.md).\n\nUsage: rhubarb [options] <inputFile>\n\n"
      "  <inputFile>                 The input file: speech audio (WAV, Ogg, FLAC, MP3, a video's sound).\n",
      "1.14", voxface::Version());
  for (const Option& o : kOptions) {
    std::string left = o.short_name.empty() ? fmt::format("--{}", o.long_name)
                                            : fmt::format("-{}, --{}", o.short_name, o.long_name);
    if (!o.value.empty()) left += fmt::format(" <{}>", o.value);
    text += fmt::format("  {:<26}  {}\n", left, o.help);
  }
  text += fmt::format("\nLevels: {}.\n\n", kLevels);
  std::fputs(text.c_str(), stdout);
}

}  // namespace

std::string InvalidCommandLine(std::string problem) {
  if (!problem.empty() && problem.back() == '.') problem.pop_back();
  return "Invalid command line: " + problem + ".";
}

std::optional<int> RunAsRhubarb(int argc, char** argv) {
  if (argc < 1) return std::nullopt;
  const std::string self(argv[0]);
  const std::string name = self.substr(self.find_last_of("/\\") + 1);
  if (name != "rhubarb" && name != "rhubarb.exe") return std::nullopt;
  const std::vector<std::string> args(argv + 1, argv + argc);
  bool machine_readable = false;
  for (const std::string& a : args) machine_readable = machine_readable || a == "--machineReadable";
  try {
    Parsed parsed;
    try {
      parsed = Parse(args);
    } catch (const UsageError& e) {
      // Every stderr line JSON in machine-readable mode, this one too (Rhubarb itself prints
      // TCLAP's text here); the exit status is Rhubarb's.
      if (machine_readable) voxface::LipsyncEvents(std::cerr).Failure(InvalidCommandLine(e.what()));
      else std::fprintf(stderr, "rhubarb: usage error: %s (see rhubarb --help)\n", e.what());
      return 1;
    }
    if (parsed.help) {
      PrintHelp();
      return 0;
    }
    if (parsed.version) {
      // Rhubarb's own lines first: the plugins read "version X.Y.Z" from them (Blender's
      // add-on searches for that pattern); the second line has no such pattern.
      std::printf("\nRhubarb Lip Sync version 1.14.0\nvoxface %s: Rhubarb Lip Sync 1.14's command line, "
                  "mouth cues from voice-driven facial motion\n\n",
                  voxface::Version().c_str());
      return 0;
    }
    parsed.job.command_line.assign(argv, argv + argc);
    RhubarbSession session(parsed.job, RhubarbCaller::kLink);
    try {
      session.Run();
    } catch (const std::exception&) {
      return 1;  // reported by the session, on every sink
    }
    return 0;
  } catch (const std::exception& e) {
    // Nothing the session could report (it could not be set up).
    if (machine_readable) voxface::LipsyncEvents(std::cerr).Failure(e.what());
    else std::fprintf(stderr, "[Fatal] Application terminating with error: %s\n", e.what());
    return 1;
  }
}

}  // namespace vox::cli
