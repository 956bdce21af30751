// Audio features for research (libvoxface): the frame-locked LPC, RASTA-PLP and prosody features
// the vocal HMM hears (TR-98-20 §2.1), as `voxface features` writes them. Column set and framing:
// docs/features.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "voxface/export.h"
#include "voxface/voxface.hpp"

namespace voxface {

// Zero and empty values mean "the library's default" (DefaultFeatureOptions() spells them out).
struct FeatureOptions {
  // Feature groups, comma-separated: rasta-plp, plp, lpc, lpcc, formants, energy, bands, pitch.
  std::string groups;
  // Rows at this video frame rate, or (analysis_rate) one per 10 ms analysis frame.
  FrameRate fps{25, 1};
  bool analysis_rate = false;
  // Exactly this many video frames (the video's own count); 0: ceil(duration * fps).
  int64_t frames = 0;
  bool deltas = false;     // append d_ columns (rastamat 9-point deltas)
  bool normalize = false;  // per-utterance mean/variance normalisation
  // Noise suppression of the PLP bands and the energy, as models trained since it exist use
  // (minimum-statistics noise estimate, spectral subtraction with a floor; docs/features.md).
  bool denoise = false;
  int lpc_order = 0;       // LPC order for lpc and lpcc
  int sample_rate = 0;     // analysis sample rate, Hz
};

// Throws UsageError naming the first value out of range (an unknown group, LPC order 100, a
// negative frame count, a sample rate outside 4-384 kHz): what ExtractFeatures checks first.
VOXFACE_API void CheckFeatureOptions(const FeatureOptions& options);

// The defaults filled in (groups listed, LPC order, 16 kHz).
VOXFACE_API FeatureOptions DefaultFeatureOptions();

// "25", "30000/1001" or "29.97" (decimal rates are read as the nearest NTSC/film ratio where
// one is meant); throws Error on anything else.
VOXFACE_API FrameRate ParseFrameRate(const std::string& text);

struct FeatureTable {
  std::vector<std::string> columns;
  std::vector<double> times;   // seconds, one per row
  std::vector<double> values;  // rows x columns, row-major
  int rows() const { return static_cast<int>(times.size()); }
};

// Features of an audio or video file's sound; throws Error naming the file.
VOXFACE_API FeatureTable ExtractFeatures(const std::string& path, const FeatureOptions& options = {});
// The same written as OUT.csv or OUT.json (replaced only once complete).
VOXFACE_API void WriteFeatures(const std::string& path, const std::string& output,
                               const FeatureOptions& options = {});
// The same, reporting the audio read ("analysing", in seconds).
VOXFACE_API void WriteFeatures(const std::string& path, const std::string& output, const FeatureOptions& options,
                               const ProgressCallback& progress);

}  // namespace voxface
