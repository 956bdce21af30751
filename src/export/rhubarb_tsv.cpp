// Rhubarb's TSV cue file (export/rhubarb_files.h).
#include <ostream>

#include "export/rhubarb_files.h"

namespace vox::exporting {

// TsvExporter.cpp: "start<TAB>shape" per cue, then the end time with the closed shape.
void WriteRhubarbTsv(const std::vector<controls::MouthCue>& cues, const RhubarbExportOptions& o,
                     std::ostream& out) {
  for (const controls::MouthCue& c : cues)
    out << rhubarb::Time(rhubarb::Centiseconds(c.start)) << '\t' << controls::MouthShapeLetter(c.shape) << '\n';
  out << rhubarb::Time(rhubarb::RangeOf(cues).end) << '\t' << controls::MouthShapeLetter(rhubarb::ClosedShape(o))
      << '\n';
}

std::shared_ptr<const Format> MakeRhubarbTsvFormat() {
  return std::make_shared<RhubarbCueFormat>(RhubarbFormat::kTsv, "rhubarb-tsv", ".tsv");
}

}  // namespace vox::exporting
