// Subcommand registry: each tools/voxface/<name>.cpp registers itself with a static
// CommandRegistrar, so adding a command touches no other file. A command's Setup adds its flags
// to a CLI11 subcommand and returns the function that runs it after parsing.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace vox::cli {

using RunFunction = std::function<void()>;

struct CommandSpec {
  std::string name;
  std::string summary;
  // Adds options to `app` (already named and described) and returns what to run.
  std::function<RunFunction(CLI::App* app)> setup;
};

std::vector<CommandSpec>& Commands();

// Thrown by a command that has already reported its failure in its own format (lipsync
// --machineReadable's JSON "failure" line): main exits 1 without printing a second line.
struct AlreadyReported : std::runtime_error {
  explicit AlreadyReported(const std::string& what, int status_ = 1, bool every_rank_ = false)
      : std::runtime_error(what), status(status_), every_rank(every_rank_) {}
  int status;  // the exit status: 1 the work failed, 2 a usage error
  // Every MPI rank of the job ends with this status (a batch's summary): no rank need stop the
  // others, so each exits normally.
  bool every_rank;
};

struct CommandRegistrar {
  explicit CommandRegistrar(CommandSpec spec) { Commands().push_back(std::move(spec)); }
};

}  // namespace vox::cli
