// Audio through one of FFmpeg's filter graphs (libavfilter), for the training perturbations
// (augment/perturbation.h): time stretching (atempo), resampling, band filters and generated
// noise are FFmpeg's well-kept filters rather than code of our own.
//
//   std::vector<float> y = FilterSamples(x, 16000, "asetrate=14400,aresample=16000,atempo=1.111111");
//   std::vector<float> n = GenerateSamples("anoisesrc=color=pink:seed=7", 16000, x.size());
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace vox::augment {

// Mono float samples at `rate` through the graph `description` (FFmpeg's filter syntax, one
// input and one output); the result is brought to `out_rate` (0: `rate`) mono. Deterministic:
// the same samples and description give the same output. Throws vox::Error quoting the
// description when FFmpeg rejects it or a filter fails.
std::vector<float> FilterSamples(const std::vector<float>& samples, int rate, const std::string& description,
                                 int out_rate = 0);

// `count` samples at `rate` from a source filter graph (no input, e.g. anoisesrc), mono float.
std::vector<float> GenerateSamples(const std::string& description, int rate, std::size_t count);

}  // namespace vox::augment
