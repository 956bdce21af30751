// `voxface animate|lipsync --batch LIST -o DIR [--resume] [--jobs N]`: one output per input in
// DIR, named after the input (DIR/STEM.EXT), on threads and, under mpirun, across ranks
// (voxface::RunBatch; docs/scale-out.md). A progress bar on rank 0; each failed input's line and
// a summary at the end; exit 1 if any input failed, after the rest are written.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace vox::cli {

struct BatchArgs {
  std::string list;  // --batch: a list file or a folder; empty: not a batch
  bool resume = false;
  int jobs = 0;
};

// --batch, --resume and --jobs, described once for both commands.
void AddBatchFlags(CLI::App* app, BatchArgs* args);
// The usage checks of a batch line: -o is one folder, no single input besides.
void CheckBatchArgs(const BatchArgs& args, const std::vector<std::string>& outputs, bool has_input);

// Every input of args.list to DIR/STEM.EXT. `verb` names the work in the progress bar and the
// summary ("lipsync").
// Throws voxface::Error for a list that cannot be read or two inputs with one output name;
// AlreadyReported (exit 1, on every rank alike) when any input failed.
void RunBatchCommand(const BatchArgs& args, const std::string& dir, const std::string& extension,
                     const std::string& verb,
                     const std::function<void(const std::string& input, const std::string& output)>& job);

}  // namespace vox::cli
