#include "export/rhubarb_files.h"

#include <array>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"

namespace vox::exporting {
namespace rhubarb {

std::int64_t Centiseconds(double seconds) { return std::llround(seconds * 100.0); }

// std::chrono computes the seconds as cs / 100.0.
std::string Time(std::int64_t cs) { return fmt::format("{:.2f}", static_cast<double>(cs) / 100.0); }

controls::MouthShape ClosedShape(const RhubarbExportOptions& o) {
  return controls::ToTargetShapeSet(controls::MouthShape::X, o.target_shapes);
}

Span RangeOf(const std::vector<controls::MouthCue>& cues) {
  if (cues.empty()) return {};
  return {Centiseconds(cues.front().start), Centiseconds(cues.back().end)};
}

std::vector<controls::MouthCue> NonEmpty(const std::vector<controls::MouthCue>& cues, const RhubarbExportOptions& o) {
  if (!cues.empty()) return cues;
  return {controls::MouthCue{0, 0, ClosedShape(o)}};
}

}  // namespace rhubarb

std::optional<RhubarbFormat> ParseRhubarbFormat(std::string_view name) {
  std::string lower;
  for (const char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "tsv") return RhubarbFormat::kTsv;
  if (lower == "xml") return RhubarbFormat::kXml;
  if (lower == "json") return RhubarbFormat::kJson;
  if (lower == "dat") return RhubarbFormat::kDat;
  return std::nullopt;
}

void WriteRhubarb(const std::vector<controls::MouthCue>& cues, std::string_view sound_file,
                  const RhubarbExportOptions& options, std::ostream& out) {
  switch (options.format) {
    case RhubarbFormat::kTsv: return WriteRhubarbTsv(cues, options, out);
    case RhubarbFormat::kXml: return WriteRhubarbXml(cues, sound_file, options, out);
    case RhubarbFormat::kJson: return WriteRhubarbJson(cues, sound_file, options, out);
    case RhubarbFormat::kDat: return WriteRhubarbDat(cues, options, out);
  }
}

std::string RhubarbSoundFile(const std::filesystem::path& path) {
  const std::u8string u8 = std::filesystem::absolute(path).u8string();
  return std::string(u8.begin(), u8.end());
}

std::string_view PrestonBlairName(controls::MouthShape shape) {
  static constexpr std::array<std::string_view, controls::kMouthShapeCount> kNames{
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

RhubarbExportOptions RhubarbOptions(RhubarbFormat format, const ExportSettings& settings) {
  RhubarbExportOptions o;
  o.format = format;
  o.target_shapes = controls::TargetShapeSet(settings.extended_shapes);
  o.dat_frame_rate = settings.dat_frame_rate;
  o.dat_use_preston_blair = settings.dat_use_preston_blair;
  if (format == RhubarbFormat::kDat && !(o.dat_frame_rate >= 24 && o.dat_frame_rate <= 100))
    Fail("Frame rate must be between 24 and 100 fps.");
  return o;
}

std::vector<controls::MouthCue> RhubarbCues(const runtime::Animation& a, const std::vector<controls::MouthShape>& shapes,
                                            const RhubarbExportOptions& options) {
  controls::MouthCueOptions cue_options;
  cue_options.target = options.target_shapes;
  const double duration = a.sample_rate > 0 ? static_cast<double>(a.samples) / a.sample_rate : 0.0;
  return controls::TimedCues(shapes, a.frame_rate.value(), cue_options, duration);
}

std::unique_ptr<FrameWriter> RhubarbCueFormat::Open(const ExportRequest& head, std::int64_t, std::ostream& out) const {
  // The cues time every frame's shape: all written at the end, from the shapes of all.
  class Writer final : public FrameWriter {
   public:
    Writer(RhubarbExportOptions options, std::ostream& out) : options_(std::move(options)), out_(out) {}
    void Block(const ExportRequest&, std::int64_t) override {}
    void Finish(const ExportRequest& end) override {
      const std::vector<controls::MouthCue> cues =
          RhubarbCues(*end.animation, end.controls(controls::kMouth).shapes, options_);
      // No audio file given (a motion from samples in memory): the metadata's soundFile is
      // empty, as Rhubarb's XML writes <soundFile/> for an empty name.
      WriteRhubarb(cues, end.audio_path.empty() ? std::string() : RhubarbSoundFile(end.audio_path), options_, out_);
    }

   private:
    RhubarbExportOptions options_;
    std::ostream& out_;
  };
  // The options first: a letter that names no shape fails before anything is written.
  return std::make_unique<Writer>(RhubarbOptions(format_, head.settings), out);
}

}  // namespace vox::exporting
