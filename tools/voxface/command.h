// Subcommand registry: each tools/voxface/<name>.cpp registers itself with a static
// CommandRegistrar, so adding a command touches no other file. A command's Setup adds its flags
// to a CLI11 subcommand and returns the function that runs it after parsing.
#pragma once

#include <functional>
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

struct CommandRegistrar {
  explicit CommandRegistrar(CommandSpec spec) { Commands().push_back(std::move(spec)); }
};

}  // namespace vox::cli
