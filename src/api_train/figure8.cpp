// voxface::RunFigure8Demo: TR-98-20 Figure 4 (eval/figure8_experiment.h), as `voxface demo
// figure8` runs it.
#include <cmath>
#include <filesystem>

#include "api/internal.h"
#include "core/atomic_file.h"
#include "core/log.h"
#include "eval/figure8_experiment.h"
#include "preview/figure8_plot.h"
#include "voxface/train.hpp"

namespace voxface {

std::string RunFigure8Demo(const Figure8Options& flags, const std::string& out_dir) {
  return detail::Guard([&] {
    vox::eval::Figure8ExperimentOptions options;
    options.training.seed = flags.seed;
    options.training.states = flags.states;
    // Data seeds follow the run seed so the seed varies everything, deterministically.
    options.train.seed = flags.seed;
    options.test.seed = flags.seed + 1;
    // Five training laps' worth of frames is kept at 300 (TR-98-20 §3's size); the test run is
    // three laps at the same speed.
    options.train.period_frames = flags.period;
    options.test.period_frames = flags.period;
    options.test.frames = static_cast<int>(std::lround(3 * flags.period));
    std::filesystem::path dir = std::filesystem::path(out_dir).lexically_normal();
    if (!dir.has_filename() && dir.has_parent_path()) dir = dir.parent_path();  // "out/figure8/"
    // The folder is the output, made here; the folder it goes in must exist, as every output's
    // must (a typo in the path should not leave a tree of folders behind).
    const std::filesystem::path parent = dir.has_parent_path() ? dir.parent_path() : std::filesystem::path(".");
    std::error_code ec;
    if (!std::filesystem::is_directory(parent, ec))
      vox::Fail("{}: cannot write here: the folder {} does not exist", dir.string(), parent.string());
    if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
      vox::Fail("{}: cannot create the folder: a file of that name exists", dir.string());
    std::filesystem::create_directory(dir, ec);
    if (ec) vox::Fail("{}: cannot create the folder: {}", dir.string(), ec.message());

    vox::LogInfo("figure8: training entropic and conventional HMMs ({} initial states, seed {})",
                 options.training.states, options.training.seed);
    const vox::eval::Figure8Result result = vox::eval::RunFigure8Experiment(options);
    const nlohmann::json report = vox::eval::Figure8Report(result, options);
    vox::WriteFileAtomically(dir / "report.json", report.dump(2) + "\n");
    vox::preview::DrawFigure8(result, dir / "figure8.png");

    for (const char* name : {"entropic", "conventional"}) {
      const auto& m = report[name];
      vox::LogInfo("  {:<12} states {:>2}  transitions {:>3}  entropy rate {:.4f} bits/frame  "
                   "Viterbi mass {:.4f}  perplexity {:.3f}  loglik {:.1f}",
                   name, m["states"].get<int>(), m["transitions"].get<int>(),
                   m["entropy_rate_bits"].get<double>(), m["viterbi_mass"].get<double>(),
                   m["perplexity"].get<double>(), m["loglik"].get<double>());
    }
    vox::LogInfo("  trajectory RMS vs noiseless curve: pos_vel {:.4f}  pos_only {:.4f}  pos_smooth {:.4f}",
                 result.pos_vel_rms, result.pos_only_rms, result.pos_smooth_rms);
    vox::LogInfo("figure8: wrote {} and {}", (dir / "report.json").string(), (dir / "figure8.png").string());
    return report.dump(2);
  });
}

}  // namespace voxface
