// The public exporters (voxface.hpp) over the export stage's one registry (export/registry.h):
// a built-in format is handed out as an Exporter that builds its request from the Motion, and an
// application's own Exporter is registered there too, so names and extensions resolve in one
// place for both.
#include <filesystem>

#include "api/internal.h"
#include "export/registry.h"

namespace voxface {
namespace {

ExportNeeds PublicNeeds(const vox::exporting::Needs& n) {
  return {n.model, n.audio, n.controls != 0, n.training};
}

vox::exporting::ExportRequest Request(const Motion& motion, const ExportContext& context) {
  vox::exporting::ExportRequest r = detail::ContextRequest(context);
  r.animation = &motion.impl().animation;
  const Motion::Impl* impl = &motion.impl();
  r.controls = [impl](unsigned parts) -> const vox::controls::Controls& { return impl->Controls(parts); };
  return r;
}

// A built-in format as the public interface.
class BuiltinExporter final : public Exporter {
 public:
  explicit BuiltinExporter(std::shared_ptr<const vox::exporting::Format> format) : format_(std::move(format)) {}
  std::string name() const override { return format_->name(); }
  std::vector<std::string> extensions() const override { return format_->extensions(); }
  ExportNeeds needs() const override { return PublicNeeds(format_->needs()); }
  const std::shared_ptr<const vox::exporting::Format>& format() const { return format_; }
  void Write(const Motion& motion, const ExportContext& context, const std::string& path) const override {
    detail::Guard([&] { format_->Write(Request(motion, context), path); });
  }
  void WriteStream(const Motion& motion, const ExportContext& context, std::ostream& out) const override {
    detail::Guard([&] { format_->Stream(Request(motion, context), out); });
  }

 private:
  std::shared_ptr<const vox::exporting::Format> format_;
};

// An application's Exporter in the registry. It is only ever written through the public API,
// which hands the application's own object back (FindExporter), so Write here is never reached
// with a request alone.
class ApplicationFormat final : public vox::exporting::Format {
 public:
  explicit ApplicationFormat(std::shared_ptr<const Exporter> exporter) : exporter_(std::move(exporter)) {}
  std::string name() const override { return exporter_->name(); }
  std::vector<std::string> extensions() const override { return exporter_->extensions(); }
  vox::exporting::Needs needs() const override {
    const ExportNeeds n = exporter_->needs();
    return {n.model, n.audio, n.controls ? vox::controls::kAllControls : 0u, n.training};
  }
  void Write(const vox::exporting::ExportRequest&, const std::filesystem::path& path) const override {
    vox::Fail("{}: the {} format is an application's exporter; write it through voxface::Export", path.string(),
              name());
  }
  const std::shared_ptr<const Exporter>& exporter() const { return exporter_; }

 private:
  std::shared_ptr<const Exporter> exporter_;
};

}  // namespace

vox::exporting::ExportRequest detail::ContextRequest(const ExportContext& context) {
  vox::exporting::ExportRequest r;
  r.model = context.model != nullptr ? &context.model->impl().model : nullptr;
  r.audio_path = context.audio_path;
  r.settings.view = context.view;
  r.settings.yaw_degrees = context.yaw_degrees;
  r.settings.width = context.width;
  r.settings.height = context.height;
  r.settings.extended_shapes = context.extended_shapes;
  r.settings.dat_frame_rate = context.dat_frame_rate;
  r.settings.dat_use_preston_blair = context.dat_use_preston_blair;
  r.progress = detail::Reporter(context.progress);
  return r;
}

std::shared_ptr<const vox::exporting::Format> detail::BuiltinFormat(const Exporter& exporter) {
  const auto* builtin = dynamic_cast<const BuiltinExporter*>(&exporter);
  return builtin != nullptr ? builtin->format() : nullptr;
}

Exporter::~Exporter() = default;

ExportNeeds Exporter::needs() const { return {}; }

void Exporter::WriteStream(const Motion&, const ExportContext&, std::ostream&) const {
  throw Error("the " + name() + " format is written to a file only, not to a stream");
}

void RegisterExporter(std::shared_ptr<const Exporter> exporter) {
  if (!exporter) throw Error("RegisterExporter: no exporter");
  detail::Guard([&] { vox::exporting::RegisterFormat(std::make_shared<ApplicationFormat>(std::move(exporter))); });
}

std::vector<std::string> ExporterNames() {
  return detail::Guard([] { return vox::exporting::FormatNames(); });
}

std::shared_ptr<const Exporter> FindExporter(const std::string& name_or_path) {
  return detail::Guard([&]() -> std::shared_ptr<const Exporter> {
    std::shared_ptr<const vox::exporting::Format> format = vox::exporting::FindFormat(name_or_path);
    if (const auto* app = dynamic_cast<const ApplicationFormat*>(format.get())) return app->exporter();
    return std::make_shared<BuiltinExporter>(std::move(format));
  });
}

void Export(const Motion& motion, const std::string& path, const ExportContext& context, const std::string& format) {
  FindExporter(format.empty() ? path : format)->Write(motion, context, path);
}

}  // namespace voxface
