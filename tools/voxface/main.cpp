// voxface: learn how a face moves when its owner speaks, then animate it from new audio.
// main() only dispatches to the registered subcommands and turns any error chain into one line.
#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

#include "command.h"
#include "voxface/voxface.hpp"

namespace vox::cli {
std::vector<CommandSpec>& Commands() {
  static std::vector<CommandSpec> commands;
  return commands;
}
}  // namespace vox::cli

int main(int argc, char** argv) {
  using namespace vox::cli;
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
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  voxface::SetLogLevel(quiet ? voxface::LogLevel::kQuiet
                             : verbose ? voxface::LogLevel::kDebug : voxface::LogLevel::kInfo);
  try {
    for (auto& [sub, run] : runs)
      if (sub->parsed() && run) run();
  } catch (const std::exception& e) {
    // The library's errors arrive as voxface::Error with their context chained in one line.
    std::fprintf(stderr, "voxface: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
