#include "export/registry.h"

#include <filesystem>
#include <map>
#include <mutex>
#include <ostream>

#include "core/error.h"
#include "core/file_format.h"

namespace vox::exporting {
namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const Format>> by_name;  // lower-case names
  Registry() {
    for (std::shared_ptr<const Format>& f : BuiltinFormats()) by_name[ToLower(f->name())] = std::move(f);
  }
};

Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

bool EndsWith(const std::string& s, const std::string& end) {
  return s.size() > end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

void Format::Stream(const ExportRequest&, std::ostream&) const {
  Fail("the {} format is written to a file only, not to a stream", name());
}

void RegisterFormat(std::shared_ptr<const Format> format) {
  VOX_ASSERT(format != nullptr);
  Registry& r = TheRegistry();
  const std::lock_guard lock(r.mutex);
  r.by_name[ToLower(format->name())] = std::move(format);
}

std::vector<std::string> FormatNames() {
  Registry& r = TheRegistry();
  const std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& [name, f] : r.by_name) names.push_back(name);
  return names;
}

std::shared_ptr<const Format> FindFormat(const std::string& name_or_path) {
  Registry& r = TheRegistry();
  const std::lock_guard lock(r.mutex);
  const std::string key = ToLower(name_or_path);
  if (const auto it = r.by_name.find(key); it != r.by_name.end()) return it->second;
  const std::string file = ToLower(std::filesystem::path(name_or_path).filename().string());
  std::shared_ptr<const Format> best;
  std::size_t best_length = 0;
  std::string known;
  for (const auto& [name, f] : r.by_name)
    for (const std::string& x : f->extensions()) {
      const std::string ext = ToLower(x);
      if (EndsWith(file, ext) && ext.size() > best_length) {
        best = f;
        best_length = ext.size();
      }
      known += (known.empty() ? "" : ", ") + x;
    }
  if (best) return best;
  const std::string ext = LowerExtension(name_or_path);
  Fail("{}: unknown output format '{}' (known: {})", name_or_path, ext.empty() ? name_or_path : ext, known);
}

}  // namespace vox::exporting
