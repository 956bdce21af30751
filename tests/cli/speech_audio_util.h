// Audio the CLI suites make at test time (nothing opaque committed): 16-bit mono WAV files, and a
// voiced buzz with pauses that the default model animates as speech. Each test writes into a
// folder of its own, so `ctest -j` never has two tests writing one file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/wav_util.h"

namespace vox::testutil {

// A scratch folder for the running test alone: TEMP/voxface_cli/SUITE.TEST, made empty.
std::filesystem::path TestDir();

// WriteWav (common/wav_util.h) writes them.

// `seconds` of a 150 Hz buzz with six harmonics, its level swinging at 4 Hz like syllables,
// quiet (1 %) for the first 0.5 s, the last 0.5 s and 0.3 s in every 3 s: speech-like enough for
// the model's voicing and mouth, and the same samples every time.
std::vector<int16_t> Buzz(double seconds, int rate = 16000);

}  // namespace vox::testutil
