// voxface::Cluster: the job's processes (include/voxface/cluster.hpp).
#include <cstdlib>

#include "api/internal.h"
#include "api_cluster/cluster_impl.h"

namespace voxface {

namespace {

std::unique_ptr<Cluster> MakeSolo() {
  return std::make_unique<Cluster>(std::make_unique<Cluster::Impl>());
}

}  // namespace

Cluster::Cluster(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Cluster::~Cluster() = default;

Cluster& Cluster::Join() {
  static std::unique_ptr<Cluster> joined = detail::Guard([] {
    int local = 1;
    std::unique_ptr<vox::Collective> world = vox::cluster::JoinMpiWorld(&local);
    if (!world) return MakeSolo();
    auto impl = std::make_unique<Impl>();
    impl->world = std::move(world);
    impl->ranks = impl->world.get();
    impl->local_size = local;
    return std::make_unique<Cluster>(std::move(impl));
  });
  return *joined;
}

const Cluster& Cluster::Solo() {
  static const std::unique_ptr<Cluster> solo = MakeSolo();
  return *solo;
}

int Cluster::rank() const { return impl_->ranks->rank(); }
int Cluster::size() const { return impl_->ranks->size(); }
bool Cluster::with_mpi() { return vox::cluster::BuiltWithMpi(); }

void Cluster::Abort(int code) const {
  if (size() > 1) vox::cluster::AbortMpi(code);
  std::exit(code);
}

}  // namespace voxface
