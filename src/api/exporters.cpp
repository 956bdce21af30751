// The exporter registry and the two formats the runtime writes itself (runtime/motion_writer.h).
#include <filesystem>
#include <map>
#include <mutex>

#include "api/api_impl.h"
#include "core/file_format.h"
#include "runtime/motion_writer.h"

namespace voxface {
namespace {


class MotionFileExporter final : public Exporter {
 public:
  MotionFileExporter(std::string name, vox::runtime::MotionFormat format) : name_(std::move(name)), format_(format) {}
  std::string name() const override { return name_; }
  std::vector<std::string> extensions() const override { return {"." + name_}; }
  void Write(const Motion& motion, const ExportContext&, const std::string& path) const override {
    detail::Guard([&] { vox::runtime::WriteMotion(motion.impl().animation, path, format_); });
  }

 private:
  std::string name_;
  vox::runtime::MotionFormat format_;
};

struct Registry {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const Exporter>> by_name;
  Registry() {
    by_name["json"] = std::make_shared<MotionFileExporter>("json", vox::runtime::MotionFormat::kJson);
    by_name["csv"] = std::make_shared<MotionFileExporter>("csv", vox::runtime::MotionFormat::kCsv);
  }
};

Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

}  // namespace

Exporter::~Exporter() = default;

void RegisterExporter(std::shared_ptr<const Exporter> exporter) {
  if (!exporter) throw Error("RegisterExporter: no exporter");
  Registry& r = TheRegistry();
  const std::lock_guard lock(r.mutex);
  r.by_name[vox::ToLower(exporter->name())] = std::move(exporter);
}

std::vector<std::string> ExporterNames() {
  Registry& r = TheRegistry();
  const std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& [name, e] : r.by_name) names.push_back(name);
  return names;
}

std::shared_ptr<const Exporter> FindExporter(const std::string& name_or_path) {
  Registry& r = TheRegistry();
  const std::lock_guard lock(r.mutex);
  const std::string key = vox::ToLower(name_or_path);
  if (const auto it = r.by_name.find(key); it != r.by_name.end()) return it->second;
  const std::string ext = vox::LowerExtension(name_or_path);
  std::string known;
  for (const auto& [name, e] : r.by_name)
    for (const std::string& x : e->extensions()) {
      if (!ext.empty() && vox::ToLower(x) == ext) return e;
      known += (known.empty() ? "" : ", ") + x;
    }
  throw Error(name_or_path + ": unknown output format '" + (ext.empty() ? name_or_path : ext) + "' (known: " +
              known + ")");
}

void Export(const Motion& motion, const std::string& path, const ExportContext& context, const std::string& format) {
  FindExporter(format.empty() ? path : format)->Write(motion, context, path);
}

}  // namespace voxface
