// `voxface adapt [--model M] AUDIO... -o ADAPTED.vxf`: the model adapted to one voice from
// recordings of it (voxface::Model::AdaptedTo; docs/animate.md "Another voice"): a VTLN warp from
// the voice's pitch against the model's speaker's, which `animate --model ADAPTED.vxf` applies.
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "output_check.h"
#include "voxface/voxface.hpp"

namespace vox::cli::adapt_cmd {
namespace {

struct AdaptArgs {
  std::vector<std::string> audio;
  std::string model;
  std::string output;
};

void RunAdapt(const AdaptArgs& a) {
  CheckOutputPath(a.output, a.audio);
  const voxface::Model model = a.model.empty() ? voxface::Model::Default() : voxface::Model::Load(a.model);
  model.AdaptedTo(a.audio).Save(a.output);
  voxface::Log(voxface::LogLevel::kInfo, "adapt: wrote " + a.output);
}

RunFunction Setup(CLI::App* app) {
  auto a = std::make_shared<AdaptArgs>();
  app->add_option("audio", a->audio, "Recordings of the voice to adapt to (any audio or video; 2 s voiced at least)")
      ->required();
  app->add_option("--model", a->model, "Model to adapt (default: the embedded GRID speaker-1 model)");
  app->add_option("-o,--output", a->output, "Adapted model to write (.vxf)")->required();
  app->parse_complete_callback([a] {
    if (std::filesystem::path(a->output).extension() != ".vxf")
      throw CLI::ValidationError("--output", "'" + a->output + "': the adapted model is a .vxf file; name it NAME.vxf");
  });
  return [a] { RunAdapt(*a); };
}

const CommandRegistrar kRegistrar({"adapt", "Adapt a model to a voice from recordings of it", Setup});

}  // namespace
}  // namespace vox::cli::adapt_cmd
