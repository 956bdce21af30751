#include <iterator>
#include <string>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "export/motion_files.h"

namespace vox::exporting {
namespace {

// A CSV header cell: quoted when it holds a separator, a quote or a line break (RFC 4180).
std::string CsvCell(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// "csv": the points alone, one row per frame (no controls are computed for it).
class MotionCsvFormat final : public Format {
 public:
  std::string name() const override { return "csv"; }
  std::vector<std::string> extensions() const override { return {".csv"}; }
  Needs needs() const override { return {}; }
  void Write(const ExportRequest& r, const std::filesystem::path& path) const override {
    CheckMotion(*r.animation);
    AtomicFile file(path);
    Stream(r, file.stream());
    file.Commit();
  }
  void Stream(const ExportRequest& r, std::ostream& out) const override { WriteMotionCsv(*r.animation, out); }
};

}  // namespace

void WriteMotionCsv(const runtime::Animation& a, std::ostream& out) {
  CheckMotion(a);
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

std::shared_ptr<const Format> MakeMotionCsvFormat() { return std::make_shared<MotionCsvFormat>(); }

}  // namespace vox::exporting
