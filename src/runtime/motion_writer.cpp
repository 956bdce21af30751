#include "runtime/motion_writer.h"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "controls/controls_writer.h"
#include "core/file_format.h"

namespace vox::runtime {
namespace {

void Check(const Animation& a) {
  const auto t = static_cast<std::size_t>(a.points.rows());
  if (a.points.cols() != 2 * static_cast<Eigen::Index>(a.point_names.size()) ||
      a.states.size() != t || static_cast<std::size_t>(a.confidence.size()) != t)
    Fail("motion: {} frames of {} coordinates, {} states, {} confidences and {} point names "
         "disagree", a.points.rows(), a.points.cols(), a.states.size(), a.confidence.size(),
         a.point_names.size());
  if (!a.points.allFinite() || !a.confidence.allFinite()) Fail("motion holds NaN or Inf");
}

// A name as a JSON string literal (quotes and escapes by nlohmann).
std::string Quoted(const std::string& s) { return nlohmann::json(s).dump(); }

// A CSV header cell: quoted when it holds a separator, a quote or a line break (RFC 4180).
std::string CsvCell(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

MotionFormat MotionFormatForPath(const std::filesystem::path& path) {
  return ChooseFormat(path, {".json", ".csv"}) == 0 ? MotionFormat::kJson : MotionFormat::kCsv;
}

void WriteMotionJson(const Animation& a, std::ostream& out, const controls::Controls* c) {
  Check(a);
  if (c != nullptr && c->opening.size() != a.frames())
    Fail("motion: {} frames of controls for {} frames of points", c->opening.size(), a.frames());
  std::string buf;
  auto it = std::back_inserter(buf);
  fmt::format_to(it, "{{\"fps\": {}, \"point_names\": [", static_cast<double>(a.frame_rate.num) / a.frame_rate.den);
  for (std::size_t p = 0; p < a.point_names.size(); ++p)
    fmt::format_to(it, "{}{}", p ? ", " : "", Quoted(a.point_names[p]));
  buf += "],\n";
  if (c != nullptr) fmt::format_to(it, "{},\n{},\n", controls::ControlNamesJson(*c), controls::MouthCuesJson(*c));
  buf += "\"frames\": [";
  std::vector<std::string> keys;
  for (const std::string& n : a.point_names) keys.push_back(Quoted(n));
  for (int t = 0; t < a.frames(); ++t) {
    fmt::format_to(it, "{}\n{{\"frame\": {}, \"time\": {:.6f}, \"state\": {}, \"confidence\": {:.6g}, "
                   "\"points\": {{", t ? "," : "", t, a.time(t), a.states[static_cast<std::size_t>(t)],
                   a.confidence(t));
    for (std::size_t p = 0; p < keys.size(); ++p) {
      const auto col = static_cast<Eigen::Index>(2 * p);
      fmt::format_to(it, "{}{}: [{:.3f}, {:.3f}]", p ? ", " : "", keys[p], a.points(t, col),
                     a.points(t, col + 1));
    }
    buf += '}';
    if (c != nullptr) fmt::format_to(it, ", \"controls\": {{{}}}", controls::FrameControlsJson(*c, t));
    buf += '}';
    if (buf.size() > (1 << 16)) {
      out << buf;
      buf.clear();
    }
  }
  buf += "\n]}\n";
  out << buf;
}

void WriteMotionCsv(const Animation& a, std::ostream& out) {
  Check(a);
  std::string buf = "frame,time,state,confidence";
  auto it = std::back_inserter(buf);
  for (const std::string& n : a.point_names)
    fmt::format_to(it, ",{},{}", CsvCell(n + "_x"), CsvCell(n + "_y"));
  buf += '\n';
  for (int t = 0; t < a.frames(); ++t) {
    fmt::format_to(it, "{},{:.6f},{},{:.6g}", t, a.time(t), a.states[static_cast<std::size_t>(t)],
                   a.confidence(t));
    for (Eigen::Index c = 0; c < a.points.cols(); ++c) fmt::format_to(it, ",{:.3f}", a.points(t, c));
    buf += '\n';
    if (buf.size() > (1 << 16)) {
      out << buf;
      buf.clear();
    }
  }
  out << buf;
}

void WriteMotion(const Animation& a, const std::filesystem::path& path, MotionFormat format,
                 const controls::Controls* c) {
  Check(a);
  AtomicFile file(path);
  if (format == MotionFormat::kJson)
    WriteMotionJson(a, file.stream(), c);
  else
    WriteMotionCsv(a, file.stream());
  file.Commit();
}

}  // namespace vox::runtime
