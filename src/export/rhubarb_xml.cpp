// Rhubarb's XML cue file (export/rhubarb_files.h).
#include <ostream>
#include <string>

#include "export/rhubarb_files.h"

namespace vox::exporting {
namespace {

// Boost.PropertyTree's encode_char_entities, which Rhubarb's XmlExporter writes through: the five
// XML entities, and a text of spaces only keeps its first space as "&#32;" so it round-trips.
std::string EscapeXml(std::string_view s) {
  if (!s.empty() && s.find_first_not_of(' ') == std::string_view::npos)
    return "&#32;" + std::string(s.size() - 1, ' ');
  std::string r;
  for (const char c : s) {
    switch (c) {
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '&': r += "&amp;"; break;
      case '"': r += "&quot;"; break;
      case '\'': r += "&apos;"; break;
      default: r += c;
    }
  }
  return r;
}

}  // namespace

// XmlExporter.cpp builds a property tree and writes it with write_xml(settings ' ', 2): the
// declaration, two spaces per level, each element on its own line, a text-only element on one
// line, attributes in insertion order (start, then end), and an empty element as <name/>.
void WriteRhubarbXml(const std::vector<controls::MouthCue>& cues, std::string_view sound_file,
                     const RhubarbExportOptions& o, std::ostream& out) {
  const rhubarb::Span range = rhubarb::RangeOf(cues);
  out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<rhubarbResult>\n  <metadata>\n";
  if (sound_file.empty()) out << "    <soundFile/>\n";
  else out << "    <soundFile>" << EscapeXml(sound_file) << "</soundFile>\n";
  out << "    <duration>" << rhubarb::Time(range.end - range.start) << "</duration>\n  </metadata>\n";
  out << "  <mouthCues>\n";
  for (const controls::MouthCue& c : rhubarb::NonEmpty(cues, o))
    out << "    <mouthCue start=\"" << rhubarb::Time(rhubarb::Centiseconds(c.start)) << "\" end=\""
        << rhubarb::Time(rhubarb::Centiseconds(c.end)) << "\">" << controls::MouthShapeLetter(c.shape) << "</mouthCue>\n";
  out << "  </mouthCues>\n</rhubarbResult>\n";
}

std::shared_ptr<const Format> MakeRhubarbXmlFormat() {
  return std::make_shared<RhubarbCueFormat>(RhubarbFormat::kXml, "rhubarb-xml", ".xml");
}

}  // namespace vox::exporting
