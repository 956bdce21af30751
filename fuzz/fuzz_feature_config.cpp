// The feature-configuration JSON a model carries (src/audio/feature_config_json.*, the
// `audio.config` section): any text, parsed as JSON and read as FeaturePipelineOptions. A
// configuration it accepts must run the feature pipeline on a short signal without a crash and
// must survive the round trip through FeatureConfigToJson (what SaveModel writes).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include <nlohmann/json.hpp>

#include "audio/audio_source.h"
#include "features/feature_config_json.h"
#include "features/feature_pipeline.h"
#include "features/frame_sink.h"
#include "audio/memory_source.h"
#include "fuzz_util.h"

namespace {

// 0.1 s of a chirp at 16 kHz: voiced enough for pitch and formants to find something.
const std::vector<float>& Chirp() {
  static const std::vector<float> samples = [] {
    std::vector<float> s(1600);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double t = static_cast<double>(i) / 16000.0;
      s[i] = static_cast<float>(0.5 * std::sin(2 * M_PI * (120 + 4000 * t) * t));
    }
    return s;
  }();
  return samples;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // nlohmann's parser is not under test: text it rejects is not a configuration at all.
  const nlohmann::json j = nlohmann::json::parse(vox::fuzz::AsText(data, size), nullptr, false);
  if (j.is_discarded()) return 0;
  return vox::fuzz::Run([&] {
    const vox::features::FeaturePipelineOptions options = vox::features::FeatureConfigFromJson(j);
    try {
      vox::features::FeatureConfigFromJson(vox::features::FeatureConfigToJson(options));
    } catch (const vox::Error& e) {
      std::fprintf(stderr, "fuzz: an accepted configuration does not read back: %s\n",
                   vox::DescribeException(e).c_str());
      std::abort();
    }
    const std::vector<float>& s = Chirp();
    auto source = vox::audio::OpenSamples(s.data(), s.size(), 16000, 1, "chirp", {});
    vox::features::FeatureTable table;
    vox::features::ExtractFeatures(*source, options, &table);
  });
}
