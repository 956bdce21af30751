// A model's provenance JSON (the `provenance` section), read back by `voxface eval` (the recorded
// training options and clips, src/pipeline/train.cpp) and by the controls (their calibration,
// src/controls/calibration.cpp). A model passed between people carries whatever its sender put
// there: every field must be checked before use, and a recorded option set must validate.
#include <cstdint>

#include <nlohmann/json.hpp>

#include "controls/calibration.h"
#include "fuzz_util.h"
#include "pipeline/train.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json p = nlohmann::json::parse(vox::fuzz::AsText(data, size), nullptr, false);
  if (p.is_discarded()) return 0;
  vox::fuzz::Run([&] { vox::pipeline::OptionsFromProvenance(p).Validate(); });
  vox::fuzz::Run([&] { vox::pipeline::ClipsFromProvenance(p); });
  vox::fuzz::Run([&] {
    if (p.is_object() && p.contains("controls_calibration"))
      vox::controls::Calibration::FromJson(p["controls_calibration"]);
  });
  return 0;
}
