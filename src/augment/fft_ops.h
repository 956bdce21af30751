// FFT convolution and cross-correlation for the perturbations (Eigen's FFT on FFTW, as the
// features use): a room's impulse response is thousands of taps, too many to convolve directly.
#pragma once

#include <cstddef>
#include <vector>

namespace vox::augment {

// x * h, truncated to x's length (the tail after the clip's end is dropped).
std::vector<float> Convolve(const std::vector<float>& x, const std::vector<float>& h);

// The delay d in [0, max_lag] at which y[i + d] best matches x[i] (largest cross-correlation):
// how far a codec's output lags its input.
std::size_t BestLag(const std::vector<float>& x, const std::vector<float>& y, std::size_t max_lag);

}  // namespace vox::augment
