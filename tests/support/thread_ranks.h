// A job of N "ranks" as threads of one process (core/collective.h), for testing what runs
// across MPI ranks without MPI: Run(n, body) starts body(ranks) on n threads, each with its own
// rank, and AllGather / Broadcast meet at a barrier as MPI's collectives do.
//
//   std::vector<std::string> bytes = ThreadRanks::Run(3, [&](const Collective& c) { return Work(c); });
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/collective.h"

namespace vox::testing {

// Runs body on `ranks` threads and returns each rank's result, in rank order. An exception on
// any rank is rethrown here (the lowest rank's) after every thread has ended.
std::vector<std::string> RunOnThreadRanks(int ranks, const std::function<std::string(const Collective&)>& body);

}  // namespace vox::testing
