// `voxface version`: what this build is and which libraries it was built against.
#include <fmt/format.h>

#include "command.h"

namespace vox::cli {
namespace {

RunFunction Setup(CLI::App*) {
  return [] { fmt::print("voxface {}\n", VOX_VERSION); };
}

const CommandRegistrar kRegistrar({"version", "Print the version", Setup});

}  // namespace
}  // namespace vox::cli
