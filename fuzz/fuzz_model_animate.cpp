// A model that loads, driven as `voxface animate` drives it: the runtime trusts only what
// ParseModel and the Animator validate (frame rate, feature configuration, HMM shapes and
// covariances, face space), so a hostile model must fail there, not crash in the feature
// pipeline, the Viterbi decoder, the trajectory solver or the controls (blendshapes, visemes,
// mouth cues), whose calibration the model's provenance JSON carries. 0.3 s of a fixed vowel-like signal
// keeps each run short; the low CRC bit (arbitrary, but fixed per input) picks hard or soft
// synthesis.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "audio/memory_source.h"
#include "controls/controls.h"
#include "fuzz_util.h"
#include "model_fixup.h"
#include "model/voxface_model.h"
#include "runtime/animate.h"

namespace {

const std::vector<float>& Speechlike() {
  static const std::vector<float> samples = [] {
    std::vector<float> s(4800);  // 0.3 s at 16 kHz
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double t = static_cast<double>(i) / 16000.0;
      s[i] = static_cast<float>(0.3 * std::sin(2 * M_PI * 140 * t) + 0.2 * std::sin(2 * M_PI * 700 * t) +
                                0.1 * std::sin(2 * M_PI * 1200 * t));
    }
    return s;
  }();
  return samples;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto bytes = vox::fuzz::RepairedModel(std::string(vox::fuzz::AsText(data, size)));
  if (!bytes) return 0;
  return vox::fuzz::Run([&] {
    const vox::model::VoxfaceModel model = vox::model::ParseModel(*bytes, "fuzz.vxf");
    vox::runtime::AnimateOptions options;
    options.soft = (static_cast<std::uint8_t>(bytes->back()) & 1) != 0;
    const vox::runtime::Animator animator(model, options);
    const std::vector<float>& s = Speechlike();
    auto source = vox::audio::OpenSamples(s.data(), s.size(), 16000, 1, "speech", animator.open_options());
    const vox::runtime::Animation a = animator.Run(*source);
    if (!a.points.allFinite()) {
      std::fprintf(stderr, "fuzz: a loaded model animates to NaN or Inf points\n");
      std::abort();
    }
    const double seconds = static_cast<double>(s.size()) / 16000.0;
    const vox::controls::Controls c =
        vox::controls::ComputeControls(model, a.points, a.energy, model.fps(), {}, seconds);
    if (!c.blendshapes.allFinite() || !c.visemes.allFinite() || !c.opening.allFinite()) {
      std::fprintf(stderr, "fuzz: a loaded model's controls hold NaN or Inf\n");
      std::abort();
    }
  });
}
