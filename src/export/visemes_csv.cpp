// "visemes-csv" (`-o x.visemes.csv`): the 15 OVRLipSync visemes per frame (controls/visemes.h:
// sil, PP, FF, TH, DD, kk, CH, SS, nn, RR, aa, E, ih, oh, ou), the weights Ready Player Me's
// `viseme_<name>` morphs, uLipSync and OVRLipSync-driven rigs take, one row per frame:
//   frame,time,sil,PP,FF,...,ou
//   0,0.000000,1.0000,0.0000,...
// Weights to four decimals (1e-4 is below any visible change of a weight in [0, 1]); each row sums
// to 1. Only the controls' mouth group is computed for it. The worked example of docs/DEVELOPING.md
// "Adding an output format".
#include <iterator>
#include <memory>
#include <ostream>
#include <string>

#include <fmt/format.h>

#include "controls/visemes.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "export/format.h"
#include "runtime/animate.h"

namespace vox::exporting {
namespace {

// Throws vox::Error when the weights are not frames x 15 or hold NaN or Inf.
void WriteVisemesCsv(const controls::Controls& c, const runtime::Animation& a, std::ostream& out) {
  const std::vector<std::string>& names = controls::VisemeNames();
  if (c.visemes.rows() != a.frames() || c.visemes.cols() != static_cast<Eigen::Index>(names.size()))
    Fail("visemes: {} x {} weights for {} frames of {} visemes", c.visemes.rows(), c.visemes.cols(), a.frames(),
         names.size());
  if (!c.visemes.allFinite()) Fail("visemes hold NaN or Inf");
  std::string buf = "frame,time";
  for (const std::string& n : names) buf += "," + n;
  buf += '\n';
  auto it = std::back_inserter(buf);
  for (int t = 0; t < a.frames(); ++t) {
    fmt::format_to(it, "{},{:.6f}", t, a.time(t));
    for (Eigen::Index k = 0; k < c.visemes.cols(); ++k) fmt::format_to(it, ",{:.4f}", c.visemes(t, k) + 0.0);
    buf += '\n';
    if (buf.size() > (1 << 16)) {  // streamed: an hour is never held as text
      out << buf;
      buf.clear();
    }
  }
  out << buf;
}

class VisemesCsvFormat final : public Format {
 public:
  std::string name() const override { return "visemes-csv"; }
  std::vector<std::string> extensions() const override { return {".visemes.csv"}; }
  Needs needs() const override { return {.controls = controls::kMouth}; }
  void Write(const ExportRequest& r, const std::filesystem::path& path) const override {
    AtomicFile file(path);
    Stream(r, file.stream());
    file.Commit();
  }
  void Stream(const ExportRequest& r, std::ostream& out) const override {
    WriteVisemesCsv(r.controls(controls::kMouth), *r.animation, out);
  }
};

}  // namespace

std::shared_ptr<const Format> MakeVisemesCsvFormat() { return std::make_shared<VisemesCsvFormat>(); }

}  // namespace vox::exporting
