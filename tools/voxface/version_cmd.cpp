// `voxface version`: what this build is and which libraries it was built against.
#include <fmt/format.h>

#include "command.h"
#include "voxface/voxface.hpp"

namespace vox::cli::version_cmd {
namespace {

RunFunction Setup(CLI::App*) {
  return [] { fmt::print("voxface {}\n", voxface::Version()); };
}

const CommandRegistrar kRegistrar({"version", "Print the version", Setup});

}  // namespace
}  // namespace vox::cli::version_cmd
