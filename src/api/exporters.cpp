// The exporter registry and the two formats the runtime writes itself (runtime/motion_writer.h).
#include <filesystem>
#include <map>
#include <mutex>

#include "api/api_impl.h"
#include "core/file_format.h"
#include "controls/controls_writer.h"
#include "core/atomic_file.h"
#include "runtime/motion_writer.h"

namespace voxface {
namespace {


class MotionFileExporter final : public Exporter {
 public:
  MotionFileExporter(std::string name, vox::runtime::MotionFormat format) : name_(std::move(name)), format_(format) {}
  std::string name() const override { return name_; }
  std::vector<std::string> extensions() const override { return {"." + name_}; }
  void Write(const Motion& motion, const ExportContext&, const std::string& path) const override {
    // The JSON carries the controls too (controls/controls_writer.h); the CSV is the points.
    detail::Guard([&] {
      vox::runtime::WriteMotion(motion.impl().animation, path, format_,
                                format_ == vox::runtime::MotionFormat::kJson ? &motion.impl().controls : nullptr);
    });
  }

 private:
  std::string name_;
  vox::runtime::MotionFormat format_;
};

// The controls alone: .controls.json (every control) and .controls.csv (Live Link Face's
// ARKit layout, which Unreal's importer and Blender add-ons read).
class ControlsExporter final : public Exporter {
 public:
  explicit ControlsExporter(bool csv) : csv_(csv) {}
  std::string name() const override { return csv_ ? "controls-csv" : "controls-json"; }
  std::vector<std::string> extensions() const override { return {csv_ ? ".controls.csv" : ".controls.json"}; }
  void Write(const Motion& motion, const ExportContext&, const std::string& path) const override {
    detail::Guard([&] {
      vox::AtomicFile file(path);
      const double fps = motion.impl().animation.frame_rate.value();
      if (csv_)
        vox::controls::WriteLiveLinkCsv(motion.impl().controls, fps, file.stream());
      else
        vox::controls::WriteControlsJson(motion.impl().controls, fps, file.stream());
      file.Commit();
    });
  }

 private:
  bool csv_;
};

struct Registry {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const Exporter>> by_name;
  Registry() {
    by_name["json"] = std::make_shared<MotionFileExporter>("json", vox::runtime::MotionFormat::kJson);
    by_name["csv"] = std::make_shared<MotionFileExporter>("csv", vox::runtime::MotionFormat::kCsv);
    by_name["controls-json"] = std::make_shared<ControlsExporter>(false);
    by_name["controls-csv"] = std::make_shared<ControlsExporter>(true);
    by_name["html"] = detail::MakeHtmlExporter();
    by_name["glb"] = detail::MakeGltfExporter(true);
    by_name["gltf"] = detail::MakeGltfExporter(false);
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
  // The longest extension the name ends with wins, so "x.controls.csv" is the controls and
  // "x.csv" the points.
  const std::string lower = vox::ToLower(std::filesystem::path(name_or_path).filename().string());
  std::shared_ptr<const Exporter> best;
  std::size_t best_length = 0;
  std::string known;
  for (const auto& [name, e] : r.by_name)
    for (const std::string& x : e->extensions()) {
      const std::string ext = vox::ToLower(x);
      if (lower.size() > ext.size() && lower.compare(lower.size() - ext.size(), ext.size(), ext) == 0 &&
          ext.size() > best_length) {
        best = e;
        best_length = ext.size();
      }
      known += (known.empty() ? "" : ", ") + x;
    }
  if (best) return best;
  const std::string ext = vox::LowerExtension(name_or_path);
  throw Error(name_or_path + ": unknown output format '" + (ext.empty() ? name_or_path : ext) + "' (known: " +
              known + ")");
}

void Export(const Motion& motion, const std::string& path, const ExportContext& context, const std::string& format) {
  FindExporter(format.empty() ? path : format)->Write(motion, context, path);
}

}  // namespace voxface
