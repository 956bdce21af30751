// Animator::AnimateFileTo (voxface.hpp): the motion written to every output as it is made
// (export/block_export.h) when each output's format can be written block by block, else made
// whole and written by each exporter.
#include "api/internal.h"
#include "audio/audio_source.h"
#include "export/block_export.h"

namespace voxface {

void Animator::AnimateFileTo(const std::string& audio_path, const std::vector<ExportOutput>& outputs,
                             const ProgressCallback& progress) const {
  detail::Guard([&] {
    std::vector<std::shared_ptr<const Exporter>> exporters;
    std::vector<vox::exporting::BlockOutput> blocks;
    for (const ExportOutput& o : outputs) {
      exporters.push_back(o.exporter ? o.exporter : FindExporter(o.path));
      std::shared_ptr<const vox::exporting::Format> format = detail::BuiltinFormat(*exporters.back());
      if (format && format->blockwise()) blocks.push_back({std::move(format), o.path, detail::ContextRequest(o.context)});
    }
    if (!outputs.empty() && blocks.size() == outputs.size()) {
      vox::exporting::BlockExport sink(impl_->model.impl().model, std::move(blocks));
      auto source = vox::audio::OpenAudio(audio_path, impl_->animator.open_options());
      impl_->animator.RunBlocks(*source, sink, detail::Reporter(progress));
      return;
    }
    const Motion motion = AnimateFile(audio_path, progress);
    for (std::size_t i = 0; i < outputs.size(); ++i) exporters[i]->Write(motion, outputs[i].context, outputs[i].path);
  });
}

}  // namespace voxface
