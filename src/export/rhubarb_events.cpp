// Rhubarb's `--machineReadable` event lines (export/rhubarb_files.h RhubarbEventWriter).
#include <array>

#include <fmt/format.h>

#include "export/rhubarb_files.h"

namespace vox::exporting {
namespace {

std::string_view LevelName(RhubarbLogLevel level) {
  static constexpr std::array<std::string_view, 6> kNames{"Trace", "Debug", "Info",
                                                          "Warn",  "Error", "Fatal"};
  return kNames[static_cast<int>(level)];
}

}  // namespace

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

}  // namespace vox::exporting
