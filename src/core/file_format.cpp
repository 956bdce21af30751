#include "core/file_format.h"

#include <algorithm>
#include <cctype>

#include "core/error.h"

namespace vox {

std::string ToLower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string LowerExtension(const std::filesystem::path& path) { return ToLower(path.extension().string()); }

int ChooseFormat(const std::filesystem::path& path, std::initializer_list<std::string_view> extensions) {
  const std::string ext = LowerExtension(path);
  int index = 0;
  std::string known;
  for (std::string_view e : extensions) {
    if (ext == e) return index;
    ++index;
    known += known.empty() ? "" : (index == static_cast<int>(extensions.size()) ? " or " : ", ");
    known += e;
  }
  Fail("{}: unknown output format '{}' (use {})", path.string(), ext.empty() ? "(none)" : ext, known);
}

}  // namespace vox
