// Rhubarb's JSON cue file (export/rhubarb_files.h); ".rhubarb.json", since ".json" is the motion.
#include <ostream>

#include "export/rhubarb_files.h"

namespace vox::exporting {

// JsonExporter.cpp writes its JSON by hand "to control the formatting": two-space indents, one
// cue per line as { "start": S, "end": E, "value": "V" }, commas only between cues.
void WriteRhubarbJson(const std::vector<controls::MouthCue>& cues, std::string_view sound_file,
                      const RhubarbExportOptions& o, std::ostream& out) {
  const rhubarb::Span range = rhubarb::RangeOf(cues);
  out << "{\n  \"metadata\": {\n    \"soundFile\": \"" << EscapeJsonLikeRhubarb(sound_file)
      << "\",\n"
      << "    \"duration\": " << rhubarb::Time(range.end - range.start) << "\n  },\n  \"mouthCues\": [\n";
  bool first = true;
  for (const controls::MouthCue& c : rhubarb::NonEmpty(cues, o)) {
    if (!first) out << ",\n";
    first = false;
    out << "    { \"start\": " << rhubarb::Time(rhubarb::Centiseconds(c.start))
        << ", \"end\": " << rhubarb::Time(rhubarb::Centiseconds(c.end)) << ", \"value\": \""
        << controls::MouthShapeLetter(c.shape) << "\" }";
  }
  out << "\n  ]\n}\n";
}

std::shared_ptr<const Format> MakeRhubarbJsonFormat() {
  return std::make_shared<RhubarbCueFormat>(RhubarbFormat::kJson, "rhubarb-json", ".rhubarb.json");
}

}  // namespace vox::exporting
