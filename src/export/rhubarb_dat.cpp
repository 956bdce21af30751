// Rhubarb's Moho/OpenToonz DAT switch file (export/rhubarb_files.h).
#include <ostream>
#include <string>

#include "core/error.h"
#include "export/rhubarb_files.h"

namespace vox::exporting {

// DatExporter.cpp (Moho switch data): frame = 1 + int(fps * seconds); a cue starting on the frame
// already written is skipped; the closing shape goes on the end frame, one later if that frame
// is taken.
void WriteRhubarbDat(const std::vector<controls::MouthCue>& cues, const RhubarbExportOptions& o,
                     std::ostream& out) {
  // Rhubarb: "Downsampling to much less than 25 fps may result in dropped frames. Upsampling to
  // more than 100 fps doesn't make sense."
  if (!(o.dat_frame_rate >= 24.0 && o.dat_frame_rate <= 100.0))
    Fail("Frame rate must be between {} and {} fps.", 24.0, 100.0);
  const auto frame = [&](std::int64_t cs) {
    return 1 + static_cast<int>(o.dat_frame_rate * (static_cast<double>(cs) / 100.0));
  };
  const auto name = [&](controls::MouthShape s) {
    return o.dat_use_preston_blair ? std::string(PrestonBlairName(s))
                                   : std::string(1, controls::MouthShapeLetter(s));
  };
  out << "MohoSwitch1\n";
  int last = 0;
  for (const controls::MouthCue& c : cues) {
    const int f = frame(rhubarb::Centiseconds(c.start));
    if (f == last) continue;
    out << f << ' ' << name(c.shape) << '\n';
    last = f;
  }
  int end = frame(rhubarb::RangeOf(cues).end);
  if (end == last) ++end;
  out << end << ' ' << name(rhubarb::ClosedShape(o)) << '\n';
}

std::shared_ptr<const Format> MakeRhubarbDatFormat() {
  return std::make_shared<RhubarbCueFormat>(RhubarbFormat::kDat, "rhubarb-dat", ".dat");
}

}  // namespace vox::exporting
