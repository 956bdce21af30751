#include <iterator>
#include <string>

#include <fmt/format.h>

#include "core/error.h"
#include "core/fixed_format.h"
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

// The CSV block by block: the header, then each block's rows.
class MotionCsvWriter final : public FrameWriter {
 public:
  MotionCsvWriter(const runtime::Animation& head, std::ostream& out) : out_(out), points_(head.point_names.size()) {
    std::string header = "frame,time,state,confidence";
    auto it = std::back_inserter(header);
    for (const std::string& n : head.point_names) fmt::format_to(it, ",{},{}", CsvCell(n + "_x"), CsvCell(n + "_y"));
    out_ << header << '\n';
  }
  void Block(const ExportRequest& r, std::int64_t first) override {
    CheckMotion(*r.animation);
    Rows(*r.animation, first);
  }
  void Finish(const ExportRequest&) override {}
  // `a` already through CheckMotion.
  void Rows(const runtime::Animation& a, std::int64_t first) {
    if (a.point_names.size() != points_) Fail("motion: {} point names, the head's {}", a.point_names.size(), points_);
    std::string buf;
    auto it = std::back_inserter(buf);
    for (int k = 0; k < a.frames(); ++k) {
      const std::int64_t t = first + k;
      fmt::format_to(it, "{},{:.6f},{},{:.6g}", t, a.time(t), a.states[static_cast<std::size_t>(k)], a.confidence(k));
      for (Eigen::Index c = 0; c < a.points.cols(); ++c) {
        buf += ',';
        AppendFixed(buf, a.points(k, c), 3);  // "{:.3f}", faster (core/fixed_format.h)
      }
      buf += '\n';
      if (buf.size() > (1 << 16)) {
        out_ << buf;
        buf.clear();
      }
    }
    out_ << buf;
  }

 private:
  std::ostream& out_;
  std::size_t points_;
};

// "csv": the points alone, one row per frame (no controls are computed for it).
class MotionCsvFormat final : public BlockFormat {
 public:
  std::string name() const override { return "csv"; }
  std::vector<std::string> extensions() const override { return {".csv"}; }
  Needs needs() const override { return {}; }
  std::unique_ptr<FrameWriter> Open(const ExportRequest& head, std::int64_t, std::ostream& out) const override {
    return std::make_unique<MotionCsvWriter>(*head.animation, out);
  }
};

}  // namespace

void WriteMotionCsv(const runtime::Animation& a, std::ostream& out) {
  CheckMotion(a);
  MotionCsvWriter(a, out).Rows(a, 0);
}

std::shared_ptr<const Format> MakeMotionCsvFormat() { return std::make_shared<MotionCsvFormat>(); }

}  // namespace vox::exporting
