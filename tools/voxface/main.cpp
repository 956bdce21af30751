// voxface: learn how a face moves when its owner speaks, then animate it from new audio.
// main() only dispatches to the registered subcommands and turns any error chain into one line.
#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

#include "command.h"
#include "rhubarb_link.h"
#include "voxface/voxface.hpp"

namespace vox::cli {
std::vector<CommandSpec>& Commands() {
  static std::vector<CommandSpec> commands;
  return commands;
}
}  // namespace vox::cli

namespace {

// Run as `rhubarb` (a link to voxface under Rhubarb Lip Sync's name), the arguments are
// Rhubarb's: they go to `voxface lipsync`, so a plugin that shells out to rhubarb works unchanged.
std::vector<std::string> Arguments(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  const std::string self = args.empty() ? "" : args[0].substr(args[0].find_last_of('/') + 1);
  if (self == "rhubarb" || self == "rhubarb.exe") {
    const bool version = argc > 1 && args[1] == "--version";
    if (!version) args.insert(args.begin() + 1, "lipsync");
  }
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace vox::cli;
  // An interrupted run leaves no "OUT.tmp-PID" behind.
  voxface::RemoveTemporariesOnSignals();
  if (const std::optional<int> status = RunAsRhubarb(argc, argv)) return *status;  // a `rhubarb` link
  const std::string version = voxface::Version();
  CLI::App app{"voxface " + version + ": voice-driven facial animation (Brand & Shan, TR-98-20)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version);
  bool quiet = false;
  bool verbose = false;
  app.add_flag("-q,--quiet", quiet, "Print errors only");
  app.add_flag("-v,--verbose", verbose, "Print debugging detail");

  std::vector<CommandSpec> specs = Commands();
  std::sort(specs.begin(), specs.end(), [](auto& a, auto& b) { return a.name < b.name; });
  std::map<CLI::App*, RunFunction> runs;
  for (const CommandSpec& spec : specs) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.summary);
    runs[sub] = spec.setup(sub);
  }

  try {
    std::vector<std::string> args = Arguments(argc, argv);
    args.erase(args.begin());
    std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
    app.parse(args);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A command-line mistake: one line, and the usage-error status of the shell convention (2),
    // as the README says ("Robustness"); 1 stays for failures of the work itself.
    std::fprintf(stderr, "voxface: usage error: %s (see voxface --help)\n", e.what());
    return 2;
  }
  voxface::SetLogLevel(quiet ? voxface::LogLevel::kQuiet
                             : verbose ? voxface::LogLevel::kDebug : voxface::LogLevel::kInfo);
  try {
    for (auto& [sub, run] : runs)
      if (sub->parsed() && run) run();
  } catch (const AlreadyReported&) {
    return 1;
  } catch (const std::exception& e) {
    // The library's errors arrive as voxface::Error with their context chained in one line.
    std::fprintf(stderr, "voxface: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
