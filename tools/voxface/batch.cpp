#include "batch.h"

#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "command.h"
#include "progress.h"
#include "voxface/cluster.hpp"
#include "voxface/voxface.hpp"

namespace vox::cli {

namespace fs = std::filesystem;

void AddBatchFlags(CLI::App* app, BatchArgs* a) {
  app->add_option("--batch", a->list,
                  "Many inputs, one output each in the -o folder (DIR/NAME.EXT): LIST is a text file with one "
                  "input per line (relative to the list's folder) or a folder of audio; threads here and, under "
                  "mpirun or srun, ranks share them (docs/scale-out.md)")
      ->type_name("LIST");
  app->add_flag("--resume", a->resume, "With --batch: skip inputs whose output exists (a rerun finishes the rest)");
  app->add_option("--jobs", a->jobs, "With --batch: worker threads per process (default: the cores, shared among "
                                     "the ranks on one machine)")
      ->type_name("N")
      ->check(CLI::Range(1, 1024));
}

void CheckBatchArgs(const BatchArgs& a, const std::vector<std::string>& outputs, bool has_input) {
  if (a.list.empty()) {
    if (a.resume) throw CLI::ValidationError("--resume", "skips a batch's finished outputs, and no --batch is given");
    if (a.jobs) throw CLI::ValidationError("--jobs", "sizes a batch, and no --batch is given");
    return;
  }
  if (has_input) throw CLI::ValidationError("--batch", "takes its inputs from LIST; give no input file besides");
  if (outputs.size() != 1)
    throw CLI::ValidationError("--batch", "writes into one folder: give it as -o DIR (once)");
}

void RunBatchCommand(const BatchArgs& a, const std::string& dir, const std::string& extension, const std::string& verb,
                     const std::function<void(const std::string&, const std::string&)>& job) {
  const voxface::Cluster& cluster = voxface::Cluster::Join();
  const std::vector<std::string> inputs = voxface::BatchInputs(a.list);
  std::error_code ec;
  fs::create_directories(dir, ec);  // on every rank: none may write before the folder is there
  if (ec) throw voxface::Error(fmt::format("{}: cannot make the output folder ({})", dir, ec.message()));
  std::vector<voxface::BatchItem> items;
  std::map<std::string, std::string> named;  // output -> the input it is for
  for (const std::string& in : inputs) {
    const std::string out = (fs::path(dir) / (fs::path(in).stem().string() + "." + extension)).string();
    if (auto [it, fresh] = named.emplace(out, in); !fresh)
      throw voxface::Error(fmt::format("--batch {}: {} and {} would both write {}", a.list, it->second, in, out));
    items.push_back({in, out});
  }
  if (cluster.size() > 1)
    voxface::Log(voxface::LogLevel::kInfo, fmt::format("{}: {} inputs on {} ranks", verb, items.size(), cluster.size()));
  voxface::BatchOptions options;
  options.threads = a.jobs;
  options.resume = a.resume;
  ProgressDisplay display;
  const voxface::BatchReport report = voxface::RunBatch(
      cluster, items, [&](const voxface::BatchItem& item) { job(item.input, item.output); }, options,
      [&](const voxface::BatchProgress& p) { display.Update({verb, "files", p.done, p.total}); });
  display.Close();
  if (cluster.root()) {
    for (const voxface::BatchFailure& f : report.failures) std::fprintf(stderr, "voxface: error: %s\n", f.message.c_str());
    voxface::Log(voxface::LogLevel::kInfo,
                 fmt::format("{}: {} of {} inputs written to {}{}, {} failed", verb, report.written, report.total, dir,
                             report.skipped ? fmt::format(" ({} done before: --resume)", report.skipped) : "",
                             report.failures.size()));
  }
  // Every rank has the whole report, so each ends with the same status, none aborting the others.
  if (!report.failures.empty())
    throw AlreadyReported(fmt::format("{} of {} inputs failed", report.failures.size(), report.total), 1, true);
}

}  // namespace vox::cli
