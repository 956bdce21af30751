// FFTW's planner is not thread-safe: only fftw_execute is (FFTW 3 manual, "Thread safety"), and
// Eigen's FFTW back end (EIGEN_FFTW_DEFAULT) makes its plans on a transform's first use of a size.
// Two threads extracting features at once (the Python module's features() from a thread pool)
// crashed inside fftw_mkplan. Every Eigen::FFT call that may plan holds this one lock; a
// transform's later calls reuse the plan cached in its Eigen::FFT object and run unlocked.
#pragma once

#include <mutex>

namespace vox {

std::mutex& FftPlanningMutex();

}  // namespace vox
