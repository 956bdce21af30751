// `voxface demo figure8 [--seed S] [--out DIR] [--states N] [--period F]`: TR-98-20 Figure 4
// (entropic vs conventional HMM on a noisy figure-eight, and three trajectory syntheses). Writes
// DIR/report.json, DIR/figure8.png.
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "command.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "eval/figure8_experiment.h"
#include "eval/figure8_plot.h"

namespace vox::cli {
namespace {

struct Figure8Flags {
  unsigned long long seed = 1;
  std::string out = "out/figure8";
  int states = 24;
  double period = 60;  // frames per lap, training and test (Figure8ExperimentOptions' default)
};

void RunFigure8(const Figure8Flags& flags) {
  eval::Figure8ExperimentOptions options;
  options.training.seed = flags.seed;
  options.training.states = flags.states;
  // Data seeds follow the run seed so --seed varies everything, deterministically.
  options.train.seed = flags.seed;
  options.test.seed = flags.seed + 1;
  // Five training laps' worth of frames is kept at 300 (TR-98-20 §3's size); the test run is
  // three laps at the same speed.
  options.train.period_frames = flags.period;
  options.test.period_frames = flags.period;
  options.test.frames = static_cast<int>(std::lround(3 * flags.period));
  const std::filesystem::path dir(flags.out);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) Fail("{}: cannot create folder: {}", dir.string(), ec.message());

  LogInfo("figure8: training entropic and conventional HMMs ({} initial states, seed {})",
          options.training.states, options.training.seed);
  const eval::Figure8Result result = eval::RunFigure8Experiment(options);
  const nlohmann::json report = eval::Figure8Report(result, options);
  WriteFileAtomically(dir / "report.json", report.dump(2) + "\n");
  eval::DrawFigure8(result, dir / "figure8.png");

  for (const char* name : {"entropic", "conventional"}) {
    const auto& m = report[name];
    LogInfo("  {:<12} states {:>2}  transitions {:>3}  entropy rate {:.4f} bits/frame  "
            "Viterbi mass {:.4f}  perplexity {:.3f}  loglik {:.1f}",
            name, m["states"].get<int>(), m["transitions"].get<int>(),
            m["entropy_rate_bits"].get<double>(), m["viterbi_mass"].get<double>(),
            m["perplexity"].get<double>(), m["loglik"].get<double>());
  }
  LogInfo("  trajectory RMS vs noiseless curve: pos_vel {:.4f}  pos_only {:.4f}  pos_smooth {:.4f}",
          result.pos_vel_rms, result.pos_only_rms, result.pos_smooth_rms);
  LogInfo("figure8: wrote {} and {}", (dir / "report.json").string(),
          (dir / "figure8.png").string());
}

RunFunction Setup(CLI::App* app) {
  app->require_subcommand(1);
  auto flags = std::make_shared<Figure8Flags>();
  CLI::App* fig = app->add_subcommand("figure8", "TR-98-20 Figure 4: entropic vs conventional HMM");
  fig->add_option("--seed", flags->seed, "Seed of data and initialisation")->capture_default_str();
  fig->add_option("--out", flags->out, "Output folder")->capture_default_str();
  fig->add_option("--states", flags->states, "Initial number of states for both estimators")
      ->capture_default_str()
      ->check(CLI::Range(2, 200));
  fig->add_option("--period", flags->period,
                  "Frames per lap of the figure-eight (20 with --states 32: one frame per state, "
                  "docs/hmm.md)")
      ->capture_default_str()
      ->check(CLI::Range(4.0, 1000.0));
  return [flags, fig] {
    if (fig->parsed()) RunFigure8(*flags);
  };
}

const CommandRegistrar kRegistrar({"demo", "Run a built-in demonstration (figure8)", Setup});

}  // namespace
}  // namespace vox::cli
