// The baseline build of the per-frame kernels, and the run-time choice between the builds.
#define VOX_KERNEL_ISA baseline
#include "synth/block_frame_kernels_impl.h"

#include "core/error.h"

namespace vox::synth::kernels {

const FrameKernels& BaselineKernels(int d) {
  static constexpr auto kTable =
      baseline::MakeTable("baseline", std::make_integer_sequence<int, kMaxKernelDim>{});
  VOX_ASSERT(d >= 1 && d <= kMaxKernelDim);
  return kTable[static_cast<size_t>(d - 1)];
}

const FrameKernels& BestKernels(int d) {
  if (const FrameKernels* fast = Avx2Kernels(d)) return *fast;
  return BaselineKernels(d);
}

}  // namespace vox::synth::kernels
