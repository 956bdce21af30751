// Helpers for the audio feature tests: synthetic signals, fixture CSVs and WAV reading.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "features/feature_pipeline.h"

namespace vox::features::testing {

// Path under ${VOX_SHARED_DIR}, or "" when ../shared is absent.
std::string SharedPath(const std::string& relative);

// Comma-separated numbers, one row per line (rastamat fixtures).
Eigen::MatrixXd ReadCsvMatrix(const std::string& path);

// Mono samples of a WAV via libsndfile at the file's own rate (first channel).
std::vector<float> ReadWav(const std::string& path, int* sample_rate);

// Sum of sinusoids at f0, 2 f0, ... up to 4 kHz with 1/h amplitudes, peak about `amplitude`.
std::vector<float> HarmonicSignal(double f0, int sample_rate, double seconds, double amplitude);

// Impulse train at f0 with the -6 dB/octave tilt of voiced speech (glottal -12, lip radiation
// +6: one pole at 0.97, the tilt LPC pre-emphasis undoes) through a cascade of second-order
// resonators (F_i, B_i): a vowel-like signal whose formants are known (Klatt 1980 cascade).
std::vector<float> SynthVowel(double f0, const std::vector<double>& formants,
                              const std::vector<double>& bandwidths, int sample_rate,
                              double seconds);

// The pipeline's table for X at RATE, pushed BLOCK samples at a time (as a stream arrives).
FeatureTable ExtractInBlocks(const std::vector<float>& x, const FeaturePipelineOptions& options,
                             std::size_t block = 1000, int rate = 16000);

}  // namespace vox::features::testing
