// The AVX2 + FMA build of the per-frame kernels. CMake compiles this file alone with
// -mavx2 -mfma -ffp-contract=fast on x86-64 (src/CMakeLists.txt); it is entered only after the
// CPU reports both features, so the rest of the program still runs on any x86-64.
#include "synth/block_frame_kernels.h"

#if defined(VOX_HAVE_AVX2_KERNELS)
#define VOX_KERNEL_ISA avx2
#include "synth/block_frame_kernels_impl.h"
#endif

namespace vox::synth::kernels {

const FrameKernels* Avx2Kernels(int d) {
#if defined(VOX_HAVE_AVX2_KERNELS)
  static const bool supported = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  static constexpr auto kTable = avx2::MakeTable("avx2+fma", std::make_integer_sequence<int, kMaxKernelDim>{});
  if (!supported || d < 1 || d > kMaxKernelDim) return nullptr;
  return &kTable[static_cast<size_t>(d - 1)];
#else
  (void)d;
  return nullptr;
#endif
}

}  // namespace vox::synth::kernels
