// `voxface demo figure8 [--seed S] [--out DIR] [--states N] [--period F]`: TR-98-20 Figure 4
// (entropic vs conventional HMM on a noisy figure-eight, and three trajectory syntheses;
// voxface::RunFigure8Demo). Writes DIR/report.json, DIR/figure8.png.
#include <memory>
#include <string>

#include "command.h"
#include "voxface/train.hpp"

namespace vox::cli::demo_cmd {
namespace {

struct Figure8Flags {
  voxface::Figure8Options options;
  std::string out = "figure8";  // in the current folder; `make demo` gives out/figure8
};

RunFunction Setup(CLI::App* app) {
  app->require_subcommand(1);
  auto flags = std::make_shared<Figure8Flags>();
  voxface::Figure8Options& o = flags->options;
  CLI::App* fig = app->add_subcommand("figure8", "TR-98-20 Figure 4: entropic vs conventional HMM");
  fig->add_option("--seed", o.seed, "Seed of data and initialisation")->capture_default_str();
  fig->add_option("--out", flags->out, "Output folder")->capture_default_str();
  fig->add_option("--states", o.states, "Initial number of states for both estimators")
      ->capture_default_str()
      ->check(CLI::Range(2, 200));
  fig->add_option("--period", o.period,
                  "Frames per lap of the figure-eight (20 with --states 32: one frame per state, docs/hmm.md)")
      ->capture_default_str()
      ->check(CLI::Range(4.0, 1000.0));
  return [flags, fig] {
    if (fig->parsed()) voxface::RunFigure8Demo(flags->options, flags->out);
  };
}

const CommandRegistrar kRegistrar({"demo", "Run a built-in demonstration (figure8)", Setup});

}  // namespace
}  // namespace vox::cli::demo_cmd
