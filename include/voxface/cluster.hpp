// voxface on many processes (libvoxface_cluster; docs/scale-out.md): the processes of one job,
// MPI ranks when an MPI launcher (mpirun, srun) started it, and batch jobs over thousands of
// inputs, on threads of one machine and across ranks.
//
//   voxface::Cluster& cluster = voxface::Cluster::Join();   // MPI world, or this process alone
//   voxface::TrainResult r = voxface::Train(clips, options, progress, cluster);
//   if (cluster.root()) r.model.Save("speaker.vxf");
//
//   voxface::BatchReport report = voxface::RunBatch(cluster, items, [&](const voxface::BatchItem& it) {
//     animator.AnimateFileTo(it.input, {it.output});
//   });
//
// Without MPI (built with VOX_WITH_MPI=OFF, or started without a launcher) everything runs in
// this one process; a job that an MPI launcher started on several ranks of a build without MPI
// fails at Join with a message saying so, instead of every rank doing the whole job.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "voxface/export.h"

namespace voxface {

class VOXFACE_API Cluster {
 public:
  // The job this process is part of. Under an MPI launcher, in a build with MPI: the world,
  // started here on the first call (MPI_Init_thread, FUNNELED: only the calling thread talks
  // to the other ranks) and finished at exit. Otherwise this process alone. Call it before
  // starting threads. Throws voxface::Error when MPI cannot start.
  static Cluster& Join();
  // This process alone, whatever launched it (what the API uses when given no cluster).
  static const Cluster& Solo();
  int rank() const;
  int size() const;
  bool root() const { return rank() == 0; }
  // True when built with Open MPI (VOX_WITH_MPI).
  static bool with_mpi();
  // Ends every rank of the job now with `code` (MPI_Abort; std::exit on one process): for an
  // error one rank meets alone, which the others, waiting in an exchange, would never see.
  [[noreturn]] void Abort(int code) const;

  struct Impl;
  const Impl& impl() const { return *impl_; }
  explicit Cluster(std::unique_ptr<Impl> impl);
  ~Cluster();
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

 private:
  std::unique_ptr<Impl> impl_;
};

// One input of a batch and the file to write for it.
struct BatchItem {
  std::string input;
  std::string output;
};

struct BatchOptions {
  // Worker threads on each rank (0: as many as the machine has cores, divided among the ranks
  // that share it, so `mpirun -np 2` on a 2-core box runs one thread each).
  int threads = 0;
  // Skip items whose output exists already (a rerun after a stop finishes the rest).
  bool resume = false;
};

struct BatchFailure {
  std::string input;
  std::string message;  // one line, naming the file and the problem
};

// What a batch did, over every rank (on rank 0; the other ranks' report holds their own part).
struct BatchReport {
  int total = 0;
  int written = 0;
  int skipped = 0;  // outputs that existed (resume)
  std::vector<BatchFailure> failures;  // in input order
};

struct BatchProgress {
  int done = 0;   // written + skipped + failed so far, over every rank
  int total = 0;
};

// Runs job(item) for every item: the ranks take every size()-th item (rank r: items r, r+size,
// ...), each on its own threads. A job that throws is recorded as a failure (its message) and
// the rest go on. job must write item.output atomically (the API's writers do: a temporary
// renamed into place) and be safe to call from several threads at once. `progress` is called
// on rank 0 only, from the calling thread, as items finish on any rank.
VOXFACE_API BatchReport RunBatch(const Cluster& cluster, const std::vector<BatchItem>& items,
                                 const std::function<void(const BatchItem&)>& job,
                                 const BatchOptions& options = {},
                                 const std::function<void(const BatchProgress&)>& progress = {});

// The inputs of a batch: LIST is a folder (its audio and video files, sorted by name) or a text
// file with one input per line (blank lines and lines starting with '#' skipped; a relative
// path is relative to the list's folder). Throws voxface::Error naming LIST when it is missing,
// unreadable or lists nothing.
VOXFACE_API std::vector<std::string> BatchInputs(const std::string& list);

}  // namespace voxface
