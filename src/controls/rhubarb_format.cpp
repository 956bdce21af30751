#include "controls/rhubarb_format.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "core/error.h"

namespace vox::controls {
namespace {

// Rhubarb's times are whole centiseconds (its timeline runs at 100 fps).
std::int64_t Centiseconds(double seconds) { return std::llround(seconds * 100.0); }

// exporters' formatDuration (tools.cpp): fmt "{0:.2f}" of the centiseconds as seconds, which
// std::chrono computes as cs / 100.0.
std::string Time(std::int64_t cs) { return fmt::format("{:.2f}", static_cast<double>(cs) / 100.0); }

// The closing shape of TSV and DAT and the placeholder cue (exporterTools.cpp dummyShapeIfEmpty).
MouthShape ClosedShape(const RhubarbExportOptions& o) {
  return ToTargetShapeSet(MouthShape::X, o.target_shapes);
}

struct Span {
  std::int64_t start = 0, end = 0;  // the animation's range, in centiseconds
};
Span RangeOf(const std::vector<MouthCue>& cues) {
  if (cues.empty()) return {};
  return {Centiseconds(cues.front().start), Centiseconds(cues.back().end)};
}

// XML and JSON never write an empty cue list: a zero-length closed mouth at 0 stands in.
std::vector<MouthCue> NonEmpty(const std::vector<MouthCue>& cues, const RhubarbExportOptions& o) {
  if (!cues.empty()) return cues;
  return {MouthCue{0, 0, ClosedShape(o)}};
}

// TsvExporter.cpp: "start<TAB>shape" per cue, then the end time with the closed shape.
void WriteTsv(const std::vector<MouthCue>& cues, const RhubarbExportOptions& o, std::ostream& out) {
  for (const MouthCue& c : cues)
    out << Time(Centiseconds(c.start)) << '\t' << MouthShapeLetter(c.shape) << '\n';
  out << Time(RangeOf(cues).end) << '\t' << MouthShapeLetter(ClosedShape(o)) << '\n';
}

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

// XmlExporter.cpp builds a property tree and writes it with write_xml(settings ' ', 2): the
// declaration, two spaces per level, each element on its own line, a text-only element on one
// line, attributes in insertion order (start, then end), and an empty element as <name/>.
void WriteXml(const std::vector<MouthCue>& cues, std::string_view sound_file,
              const RhubarbExportOptions& o, std::ostream& out) {
  const Span range = RangeOf(cues);
  out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<rhubarbResult>\n  <metadata>\n";
  if (sound_file.empty()) out << "    <soundFile/>\n";
  else out << "    <soundFile>" << EscapeXml(sound_file) << "</soundFile>\n";
  out << "    <duration>" << Time(range.end - range.start) << "</duration>\n  </metadata>\n";
  out << "  <mouthCues>\n";
  for (const MouthCue& c : NonEmpty(cues, o))
    out << "    <mouthCue start=\"" << Time(Centiseconds(c.start)) << "\" end=\""
        << Time(Centiseconds(c.end)) << "\">" << MouthShapeLetter(c.shape) << "</mouthCue>\n";
  out << "  </mouthCues>\n</rhubarbResult>\n";
}

// JsonExporter.cpp writes its JSON by hand "to control the formatting": two-space indents, one
// cue per line as { "start": S, "end": E, "value": "V" }, commas only between cues.
void WriteJson(const std::vector<MouthCue>& cues, std::string_view sound_file,
               const RhubarbExportOptions& o, std::ostream& out) {
  const Span range = RangeOf(cues);
  out << "{\n  \"metadata\": {\n    \"soundFile\": \"" << EscapeJsonLikeRhubarb(sound_file)
      << "\",\n"
      << "    \"duration\": " << Time(range.end - range.start) << "\n  },\n  \"mouthCues\": [\n";
  bool first = true;
  for (const MouthCue& c : NonEmpty(cues, o)) {
    if (!first) out << ",\n";
    first = false;
    out << "    { \"start\": " << Time(Centiseconds(c.start))
        << ", \"end\": " << Time(Centiseconds(c.end)) << ", \"value\": \""
        << MouthShapeLetter(c.shape) << "\" }";
  }
  out << "\n  ]\n}\n";
}

// DatExporter.cpp (Moho switch data): frame = 1 + int(fps * seconds); a cue starting on the frame
// already written is skipped; the closing shape goes on the end frame, one later if that frame
// is taken.
void WriteDat(const std::vector<MouthCue>& cues, const RhubarbExportOptions& o, std::ostream& out) {
  // Rhubarb: "Downsampling to much less than 25 fps may result in dropped frames. Upsampling to
  // more than 100 fps doesn't make sense."
  if (!(o.dat_frame_rate >= 24.0 && o.dat_frame_rate <= 100.0))
    Fail("Frame rate must be between {} and {} fps.", 24.0, 100.0);
  const auto frame = [&](std::int64_t cs) {
    return 1 + static_cast<int>(o.dat_frame_rate * (static_cast<double>(cs) / 100.0));
  };
  const auto name = [&](MouthShape s) {
    return o.dat_use_preston_blair ? std::string(PrestonBlairName(s))
                                   : std::string(1, MouthShapeLetter(s));
  };
  out << "MohoSwitch1\n";
  int last = 0;
  for (const MouthCue& c : cues) {
    const int f = frame(Centiseconds(c.start));
    if (f == last) continue;
    out << f << ' ' << name(c.shape) << '\n';
    last = f;
  }
  int end = frame(RangeOf(cues).end);
  if (end == last) ++end;
  out << end << ' ' << name(ClosedShape(o)) << '\n';
}

std::string_view LevelName(RhubarbLogLevel level) {
  static constexpr std::array<std::string_view, 6> kNames{"Trace", "Debug", "Info",
                                                          "Warn",  "Error", "Fatal"};
  return kNames[static_cast<int>(level)];
}

}  // namespace

std::optional<RhubarbFormat> ParseRhubarbFormat(std::string_view name) {
  std::string lower;
  for (const char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "tsv") return RhubarbFormat::kTsv;
  if (lower == "xml") return RhubarbFormat::kXml;
  if (lower == "json") return RhubarbFormat::kJson;
  if (lower == "dat") return RhubarbFormat::kDat;
  return std::nullopt;
}

void WriteRhubarb(const std::vector<MouthCue>& cues, std::string_view sound_file,
                  const RhubarbExportOptions& options, std::ostream& out) {
  switch (options.format) {
    case RhubarbFormat::kTsv: return WriteTsv(cues, options, out);
    case RhubarbFormat::kXml: return WriteXml(cues, sound_file, options, out);
    case RhubarbFormat::kJson: return WriteJson(cues, sound_file, options, out);
    case RhubarbFormat::kDat: return WriteDat(cues, options, out);
  }
}

std::string RhubarbSoundFile(const std::filesystem::path& path) {
  const std::u8string u8 = std::filesystem::absolute(path).u8string();
  return std::string(u8.begin(), u8.end());
}

std::string_view PrestonBlairName(MouthShape shape) {
  static constexpr std::array<std::string_view, kMouthShapeCount> kNames{
      "MBP", "etc", "E", "AI", "O", "U", "FV", "L", "rest"};
  return kNames[static_cast<int>(shape)];
}

std::string EscapeJsonLikeRhubarb(std::string_view utf8) {
  std::string r;
  const auto unit = [&r](std::uint32_t u) {
    switch (u) {
      case '"': r += "\\\""; break;
      case '\\': r += "\\\\"; break;
      case '\b': r += "\\b"; break;
      case '\f': r += "\\f"; break;
      case '\n': r += "\\n"; break;
      case '\r': r += "\\r"; break;
      case '\t': r += "\\t"; break;
      default:
        if (u < 0x20 || u >= 0x80) r += fmt::format("\\u{:04x}", u);
        else r += static_cast<char>(u);
    }
  };
  for (std::size_t i = 0; i < utf8.size();) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(utf8[k]); };
    const unsigned char lead = byte(i);
    const int length = lead < 0x80           ? 1
                       : (lead >> 5) == 0x6  ? 2
                       : (lead >> 4) == 0xe  ? 3
                       : (lead >> 3) == 0x1e ? 4
                                             : 0;
    if (length == 0 || i + length > utf8.size()) Fail("text is not valid UTF-8 (at byte {})", i);
    std::uint32_t cp = length == 1 ? lead : lead & (0x7f >> length);
    for (int k = 1; k < length; ++k) {
      if ((byte(i + k) & 0xc0) != 0x80) Fail("text is not valid UTF-8 (at byte {})", i);
      cp = (cp << 6) | (byte(i + k) & 0x3f);
    }
    static constexpr std::uint32_t kMinForLength[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kMinForLength[length] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff))
      Fail("text is not valid UTF-8 (at byte {})", i);
    if (cp >= 0x10000) {
      unit(0xd800 + ((cp - 0x10000) >> 10));
      unit(0xdc00 + ((cp - 0x10000) & 0x3ff));
    } else {
      unit(cp);
    }
    i += length;
  }
  return r;
}

void RhubarbEventWriter::Line(std::string_view type_and_fields, RhubarbLogLevel level,
                              std::string_view message) {
  out_ << "{ " << type_and_fields << ", \"log\": { \"level\": \"" << LevelName(level)
       << "\", \"message\": \"" << EscapeJsonLikeRhubarb(message) << "\" } }" << std::endl;
}

void RhubarbEventWriter::Start(std::string_view input_file) {
  Line(fmt::format("\"type\": \"start\", \"file\": \"{}\"", EscapeJsonLikeRhubarb(input_file)),
       RhubarbLogLevel::kInfo, fmt::format("Application startup. Input file: {}.", input_file));
}

void RhubarbEventWriter::Progress(double progress) {
  const int percent = static_cast<int>(progress * 100);
  if (percent <= last_percent_) return;
  last_percent_ = percent;
  Line(fmt::format("\"type\": \"progress\", \"value\": {:.2f}", progress), RhubarbLogLevel::kTrace,
       fmt::format("Progress: {}%", percent));
}

void RhubarbEventWriter::Success() {
  Line("\"type\": \"success\"", RhubarbLogLevel::kInfo, "Application terminating normally.");
}

void RhubarbEventWriter::Failure(std::string_view reason) {
  Line(fmt::format("\"type\": \"failure\", \"reason\": \"{}\"", EscapeJsonLikeRhubarb(reason)),
       RhubarbLogLevel::kFatal, fmt::format("Application terminating with error: {}", reason));
}

void RhubarbEventWriter::Log(RhubarbLogLevel level, std::string_view message) {
  if (level >= min_level_) Line("\"type\": \"log\"", level, message);
}

}  // namespace vox::controls
