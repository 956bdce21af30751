// Tracks import (src/track/tracks_import.*): OpenFace 2.0 CSV, plain and voxface points CSV and
// our tracks JSON, chosen by content as `voxface train --tracks` chooses. Tracks it accepts must
// be whole: one time per frame, and finite points, head-fixed points and confidences (every
// later stage trusts that, and the writers refuse NaN only when it is too late to say why).
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "fuzz_util.h"
#include "track/import/tracks_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return vox::fuzz::Run([&] {
    const vox::track::Tracks tr = vox::track::ParseTracks(vox::fuzz::AsText(data, size), "fuzz-tracks", 25);
    const bool whole = tr.frames() > 0 && tr.points() > 0 &&
                       static_cast<int>(tr.time_s.size()) == tr.frames() &&
                       static_cast<int>(tr.head.size()) == tr.frames() && tr.x.allFinite() &&
                       tr.y.allFinite() && tr.rx.allFinite() && tr.ry.allFinite() &&
                       tr.conf.allFinite() && tr.fps > 0 && std::isfinite(tr.fps);
    if (!whole) {
      std::fprintf(stderr, "fuzz: imported tracks are empty, inconsistent or not finite\n");
      std::abort();
    }
    for (double t : tr.time_s)
      if (!std::isfinite(t)) {
        std::fprintf(stderr, "fuzz: an imported frame time is not finite\n");
        std::abort();
      }
  });
}
