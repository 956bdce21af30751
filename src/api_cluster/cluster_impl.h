// What a voxface::Cluster holds: the stages' view of the job's processes (core/collective.h),
// for libvoxface_train to hand to LoadClips and EM. Not installed.
#pragma once

#include <memory>

#include "core/collective.h"
#include "voxface/cluster.hpp"

namespace voxface {

struct Cluster::Impl {
  std::unique_ptr<vox::Collective> world;               // the MPI world, when there is one
  const vox::Collective* ranks = &vox::SingleProcess();  // never null: world or this process
  // The ranks that share this machine (OMPI_COMM_WORLD_LOCAL_SIZE; 1 alone), so a batch's
  // threads divide its cores among them.
  int local_size = 1;
};

}  // namespace voxface

namespace vox::cluster {

// The MPI world as a Collective, or null when this build has no MPI or no launcher started
// the process (mpi_world.cpp). Throws vox::Error when a launcher started several ranks of a
// build without MPI, or MPI fails to start.
std::unique_ptr<Collective> JoinMpiWorld(int* local_size);
// Whether an MPI launcher started this process (its environment says so), and on how many ranks
// (0 when it cannot tell).
bool LaunchedByMpi(int* world_size);
[[noreturn]] void AbortMpi(int code);
bool BuiltWithMpi();

}  // namespace vox::cluster
