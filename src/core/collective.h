// The processes of one job (MPI ranks under mpirun or srun; one process otherwise) and the two
// exchanges training needs (issue 26, docs/scale-out.md).
//
// Why gathering and not a summing all-reduce: a model must be byte-identical whatever the number
// of ranks. Floating-point addition is not associative, so a statistic summed per rank and then
// across ranks depends on where the shards end. Instead each rank computes the per-item results
// it owns (a clip's track and features; a sequence's posteriors; a state's covariance), every
// rank receives every item's result in item order (GatherItems, one MPI_Allgatherv), and every
// rank then sums them in that fixed order: exactly the single-process sums, on every rank.
//
//   const Collective& c = SingleProcess();            // or the MPI world (libvoxface_cluster)
//   std::vector<std::string> all = GatherItems(c, clips.size(), [&](size_t i) { return Pack(i); });
//
// Index conventions: items 0..count-1; rank r of size() owns one contiguous run of them (Shard).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace vox {

class Collective {
 public:
  virtual ~Collective();
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool root() const { return rank() == 0; }
  // Every rank's bytes, in rank order, on every rank (MPI_Allgatherv). Collective: every rank
  // calls it the same number of times in the same order.
  virtual std::vector<std::string> AllGather(const std::string& bytes) const = 0;
  // Rank `root`'s bytes on every rank (MPI_Bcast); the others' argument is ignored.
  virtual std::string Broadcast(const std::string& bytes, int root) const = 0;
  // Progress between collectives: a rank other than 0 tells rank 0 it finished `count` more
  // items (a non-blocking send); rank 0 collects what has arrived without waiting (Drain). On
  // one process these do nothing.
  virtual void Tell(int count) const = 0;
  virtual int Drain() const = 0;
};

// This process alone: rank 0 of 1; AllGather and Broadcast hand the argument back.
const Collective& SingleProcess();

// The contiguous items [begin, end) rank `rank` of `size` owns.
struct Shard {
  size_t begin = 0;
  size_t end = 0;
  bool Owns(size_t i) const { return i >= begin && i < end; }
};
// By count: runs of count/size items, the first count%size one longer.
Shard ShardOf(size_t count, int rank, int size);
// By weight (a sequence's frames): item i goes to the rank whose equal share of the total weight
// holds the middle of item i's weight, so ranks get about equal work whatever the clips' lengths
// and an item is never split. Depends only on the weights: every rank computes the same cut.
Shard ShardByWeight(const std::vector<double>& weights, int rank, int size);

// Runs compute(i) for the items of this rank's shard (ShardByWeight, or ShardOf with no weights)
// and returns every item's bytes, in item order, on every rank. An exception from compute is
// carried to every rank: all of them then throw the error of the lowest failing item, with its
// message, so a bad clip ends the job the same way on 1 rank or 64. `done` (if set) is called
// after each item this rank computes.
std::vector<std::string> GatherItems(const Collective& c, size_t count,
                                     const std::function<std::string(size_t)>& compute,
                                     const std::vector<double>& weights = {},
                                     const std::function<void(size_t)>& done = {});

}  // namespace vox
