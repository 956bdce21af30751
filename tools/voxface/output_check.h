// Output paths checked before the long work (tracking a minute of video, training on 100 clips):
// the folder must exist, and the output must not be one of the inputs (writing the motion over
// the audio it came from would destroy the input). Errors name the path, one line.
#pragma once

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "voxface/voxface.hpp"

namespace vox::cli {

inline void CheckOutputPath(const std::string& path, const std::vector<std::string>& inputs = {}) {
  if (path.empty()) return;
  namespace fs = std::filesystem;
  const fs::path p(path);
  const fs::path folder = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw voxface::Error(path + ": cannot write here: the folder " + folder.string() + " does not exist");
  if (fs::is_directory(p, ec)) throw voxface::Error(path + ": is a folder, not a file to write");
  for (const std::string& in : inputs)
    if (fs::exists(p, ec) && fs::equivalent(p, in, ec))
      throw voxface::Error(path + ": the output would overwrite the input " + in);
}

}  // namespace vox::cli
