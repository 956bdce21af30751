// The MPI world as a vox::Collective (Open MPI; built when VOX_WITH_MPI is on). Without MPI the
// same functions say there is no world, and refuse a job a launcher started on several ranks.
#include <algorithm>
#include <cstdlib>
#include <memory>
#include <deque>
#include <string>
#include <vector>

#include "api_cluster/cluster_impl.h"
#include "core/error.h"
#include "core/log.h"

#ifdef VOX_WITH_MPI
#include <mpi.h>
#endif

namespace vox::cluster {

namespace {

int EnvInt(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : 0;
}

}  // namespace

bool LaunchedByMpi(int* world_size) {
  // Open MPI's mpirun, then PMIx (srun --mpi=pmix, Open MPI 4+), then PMI (MPICH, Slurm's pmi2).
  for (const char* rank : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(rank)) {
      *world_size = 0;
      for (const char* size : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_NTASKS"})
        if (EnvInt(size) > 0) {
          *world_size = EnvInt(size);
          break;
        }
      return true;
    }
  return false;
}

#ifdef VOX_WITH_MPI

bool BuiltWithMpi() { return true; }

namespace {

constexpr int kProgressTag = 7;
// The most one MPI_Allgatherv round moves in all: 1 GiB, within MPI's int counts (AllGather).
constexpr long long kRoundTotal = 1LL << 30;

[[noreturn]] void FailMpi(const char* call, int code) {
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  Fail("MPI: {} failed ({}); another rank of the job has probably stopped", call, std::string(text, length));
}

void Check(const char* call, int code) {
  if (code != MPI_SUCCESS) FailMpi(call, code);
}

class MpiWorld final : public Collective {
 public:
  MpiWorld() {
    Check("MPI_Comm_dup", MPI_Comm_dup(MPI_COMM_WORLD, &comm_));
    // Progress messages on a communicator of their own, so they never meet a collective's.
    Check("MPI_Comm_dup", MPI_Comm_dup(MPI_COMM_WORLD, &progress_));
    MPI_Comm_set_errhandler(comm_, MPI_ERRORS_RETURN);
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
    // VOXFACE_MPI_ROUND_BYTES: smaller rounds, so a test sees many on a small job.
    if (const char* r = std::getenv("VOXFACE_MPI_ROUND_BYTES"); r && std::atoll(r) > 0)
      round_total_ = std::min(kRoundTotal, std::atoll(r));
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  // What the exchanges moved and cost, for docs/scale-out.md's cost model: `voxface -v` prints it
  // on rank 0 when MPI ends (Finish).
  ~MpiWorld() override {
    if (rank_ == 0)
      LogDebug("MPI: {} exchanges on {} ranks moved {:.1f} MB in all (the largest {:.2f} MB) in {:.3f} s",
               exchanges_, size_, bytes_ / 1e6, largest_ / 1e6, seconds_);
  }

  std::vector<std::string> AllGather(const std::string& bytes) const override {
    const double start = MPI_Wtime();
    long long mine = static_cast<long long>(bytes.size());
    std::vector<long long> sizes(static_cast<size_t>(size_), 0);
    Check("MPI_Allgather", MPI_Allgather(&mine, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, comm_));
    long long total = 0;
    std::vector<std::string> out(sizes.size());
    for (size_t r = 0; r < sizes.size(); ++r) {
      total += sizes[r];
      out[r].resize(static_cast<size_t>(sizes[r]));
    }
    // MPI counts are ints: the exchange goes in rounds of at most kRoundTotal bytes (the loaded
    // clips of ten hours of video are ~4 GB), each rank sending its next piece in each.
    const long long per_rank = std::max(1LL, round_total_ / size_);
    std::vector<int> counts(sizes.size()), displs(sizes.size());
    for (long long offset = 0;; offset += per_rank) {
      long long round_total = 0;
      for (size_t r = 0; r < sizes.size(); ++r) {
        counts[r] = static_cast<int>(std::clamp(sizes[r] - offset, 0LL, per_rank));
        displs[r] = static_cast<int>(round_total);
        round_total += counts[r];
      }
      if (round_total == 0) break;
      std::string round(static_cast<size_t>(round_total), '\0');
      const int own = counts[static_cast<size_t>(rank_)];
      Check("MPI_Allgatherv", MPI_Allgatherv(bytes.data() + std::min<long long>(offset, mine), own, MPI_BYTE,
                                             round.data(), counts.data(), displs.data(), MPI_BYTE, comm_));
      for (size_t r = 0; r < sizes.size(); ++r)
        std::copy_n(round.data() + displs[r], counts[r], out[r].data() + offset);
    }
    ++exchanges_;
    bytes_ += static_cast<double>(total);
    largest_ = std::max(largest_, static_cast<double>(total));
    seconds_ += MPI_Wtime() - start;
    return out;
  }

  std::string Broadcast(const std::string& bytes, int root) const override {
    long long n = static_cast<long long>(bytes.size());
    Check("MPI_Bcast", MPI_Bcast(&n, 1, MPI_LONG_LONG, root, comm_));
    if (n > 0x7fffffffLL) Fail("MPI: a broadcast of {} bytes is over MPI's 2 GiB", n);
    std::string out = rank_ == root ? bytes : std::string(static_cast<size_t>(n), '\0');
    Check("MPI_Bcast", MPI_Bcast(out.data(), static_cast<int>(n), MPI_BYTE, root, comm_));
    return out;
  }

  void Tell(int count) const override {
    if (rank_ == 0 || count <= 0) return;
    sent_.push_back(count);  // a deque: the buffer stays put until the send is done
    MPI_Request request;
    Check("MPI_Isend", MPI_Isend(&sent_.back(), 1, MPI_INT, 0, kProgressTag, progress_, &request));
    MPI_Request_free(&request);
  }

  int Drain() const override {
    if (rank_ != 0) return 0;
    int total = 0;
    for (;;) {
      int waiting = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, kProgressTag, progress_, &waiting, &status);
      if (!waiting) return total;
      int count = 0;
      MPI_Recv(&count, 1, MPI_INT, status.MPI_SOURCE, kProgressTag, progress_, MPI_STATUS_IGNORE);
      total += count;
    }
  }

 private:
  MPI_Comm comm_ = MPI_COMM_NULL, progress_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  mutable std::deque<int> sent_;
  long long round_total_ = kRoundTotal;
  mutable long long exchanges_ = 0;
  mutable double bytes_ = 0, largest_ = 0, seconds_ = 0;
};

void Finish() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

}  // namespace

std::unique_ptr<Collective> JoinMpiWorld(int* local_size) {
  int world = 0;
  if (!LaunchedByMpi(&world)) return nullptr;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    Fail("MPI: MPI_Init_thread failed; is this job started by mpirun or srun of the same MPI?");
  std::atexit(Finish);
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  *local_size = std::max(1, EnvInt("OMPI_COMM_WORLD_LOCAL_SIZE"));
  return std::make_unique<MpiWorld>();
}

void AbortMpi(int code) {
  int started = 0;
  MPI_Initialized(&started);
  if (started) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

#else

bool BuiltWithMpi() { return false; }

std::unique_ptr<Collective> JoinMpiWorld(int*) {
  int world = 0;
  if (LaunchedByMpi(&world) && world > 1)
    Fail("this voxface was built without MPI (VOX_WITH_MPI=OFF), so its {} ranks cannot share the work and "
         "each would do the whole job; rebuild with libopenmpi-dev installed, or run one process",
         world);
  return nullptr;
}

void AbortMpi(int code) { std::exit(code); }

#endif

}  // namespace vox::cluster
