#include "core/fft_planning.h"

namespace vox {

std::mutex& FftPlanningMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace vox
