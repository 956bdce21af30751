// voxface: learn how a face moves when its owner speaks, then animate it from new audio.
// main() only dispatches to the registered subcommands and turns any error chain into one line.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "command.h"
#include "rhubarb_link.h"
#include "voxface/cluster.hpp"
#include "voxface/lipsync.hpp"
#include "voxface/voxface.hpp"

namespace vox::cli {
std::vector<CommandSpec>& Commands() {
  static std::vector<CommandSpec> commands;
  return commands;
}
}  // namespace vox::cli

namespace {

// The subcommand the line names: the first word that is not a flag (the global flags take no
// value), or "" when there is none.
std::string CommandWord(const std::vector<std::string>& args) {
  for (std::size_t i = 1; i < args.size(); ++i)
    if (args[i].empty() || args[i][0] != '-') return args[i];
  return "";
}

// One line, the usage-error status of the shell convention (2), and where to read more: the
// subcommand's own help when there is one (README "Exit status"); 1 stays for the work's failures.
int UsageError(const std::string& command, const std::string& message) {
  const std::string help = command.empty() ? "voxface --help" : "voxface " + command + " --help";
  std::fprintf(stderr, "voxface: usage error: %s (see %s)\n", message.c_str(), help.c_str());
  return 2;
}

// An error ends the command. On one process: the line, and the status. Among MPI ranks the
// others may be waiting in an exchange this rank will never join, so the job is ended
// (MPI_Abort). Most errors (a bad clip, an option) reach every rank alike; rank 0 reports those
// and ends the job at once. A rank other than 0 waits a moment first, and reports only if the job
// is still running then: an error it met alone (rank 0 did not end the job).
int Failed(const voxface::Cluster& cluster, int status, const std::string& line) {
  if (cluster.size() > 1 && !cluster.root()) std::this_thread::sleep_for(std::chrono::seconds(3));
  if (!line.empty()) {
    if (cluster.size() > 1 && !cluster.root())
      std::fprintf(stderr, "voxface: error: rank %d: %s\n", cluster.rank(), line.c_str());
    else
      std::fprintf(stderr, "voxface: error: %s\n", line.c_str());
  }
  if (cluster.size() > 1) {
    std::fflush(stderr);
    cluster.Abort(status);
  }
  return status;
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
  std::vector<std::string> names;
  for (const CommandSpec& spec : specs) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.summary);
    // -q and -v anywhere on the line: a flag the subcommand does not know falls through to here
    // (lipsync's own -q, Rhubarb's, is found first).
    sub->fallthrough();
    runs[sub] = spec.setup(sub);
    names.push_back(spec.name);
  }

  std::vector<std::string> args(argv, argv + argc);
  const std::string command = CommandWord(args);
  // `voxface help [COMMAND]`, as git and cargo have it; an unknown word is named as such, not as
  // a missing subcommand.
  if (command == "help") {
    const std::string topic = CommandWord(std::vector<std::string>(args.begin() + 1, args.end()));
    if (topic.empty()) {
      std::fputs(app.help().c_str(), stdout);
      return 0;
    }
    if (std::find(names.begin(), names.end(), topic) == names.end())
      return UsageError("", "unknown command '" + topic + "' (commands: " + CLI::detail::join(names, ", ") + ")");
    std::fputs(app.get_subcommand(topic)->help().c_str(), stdout);
    return 0;
  }
  if (!command.empty() && std::find(names.begin(), names.end(), command) == names.end())
    return UsageError("", "unknown command '" + command + "' (commands: " + CLI::detail::join(names, ", ") +
                              "; voxface help COMMAND)");

  // Before parsing, which consumes `args`.
  const bool batch = std::any_of(args.begin(), args.end(),
                                 [](const std::string& a) { return a == "--batch" || a.rfind("--batch=", 0) == 0; });
  const bool machine_readable =
      command == "lipsync" && std::find(args.begin(), args.end(), "--machineReadable") != args.end();
  try {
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
    // `lipsync --machineReadable` keeps every stderr line JSON, its usage errors too (Rhubarb's
    // failure event and status; the lipsync command reports those it finds itself the same way).
    if (machine_readable) {
      voxface::LipsyncEvents(std::cerr).Failure(InvalidCommandLine(e.what()));
      return 1;
    }
    return UsageError(command, e.what());
  }
  voxface::SetLogLevel(quiet ? voxface::LogLevel::kQuiet
                             : verbose ? voxface::LogLevel::kDebug : voxface::LogLevel::kInfo);
  const voxface::Cluster* cluster = &voxface::Cluster::Solo();
  // A failure under MPI: see Failed.
  auto failed = [&](int status, const std::string& line) { return Failed(*cluster, status, line); };
  try {
    // The MPI world when mpirun or srun started this process (docs/scale-out.md); the other
    // ranks print errors only, rank 0 speaks for the job.
    cluster = &voxface::Cluster::Join();
    if (!cluster->root()) voxface::SetLogLevel(voxface::LogLevel::kQuiet);
    // Only training and batches share their work; any other command on N ranks would do the
    // same work N times, racing to write the same files.
    if (cluster->size() > 1 && command != "train" && !((command == "animate" || command == "lipsync") && batch)) {
      if (cluster->root())
        UsageError(command, fmt::format("{} ranks: only `train` and `animate|lipsync --batch` share their work among "
                                        "MPI ranks; run `{}` as one process", cluster->size(), command));
      return 2;  // every rank alike, so none need stop the others
    }
    for (auto& [sub, run] : runs)
      if (sub->parsed() && run) run();
  } catch (const AlreadyReported& e) {
    if (e.every_rank) return e.status;
    return failed(e.status, "");
  } catch (const voxface::UsageError& e) {
    // A mistake the library's own checks caught (an option only the model can judge).
    if (cluster->size() > 1) return failed(2, e.what());
    return UsageError(command, e.what());
  } catch (const std::exception& e) {
    // The library's errors arrive as voxface::Error with their context chained in one line.
    return failed(1, e.what());
  }
  return 0;
}
