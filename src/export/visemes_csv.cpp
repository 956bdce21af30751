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
#include "core/error.h"
#include "core/fixed_format.h"
#include "export/format.h"
#include "runtime/animate.h"

namespace vox::exporting {
namespace {

// The header, then each block's rows. Throws vox::Error when a block's weights are not frames x 15
// or hold NaN or Inf.
class VisemesCsvWriter final : public FrameWriter {
 public:
  explicit VisemesCsvWriter(std::ostream& out) : out_(out) {
    std::string header = "frame,time";
    for (const std::string& n : controls::VisemeNames()) header += "," + n;
    out_ << header << '\n';
  }
  void Block(const ExportRequest& r, std::int64_t first) override {
    const controls::Controls& c = r.controls(controls::kMouth);
    const runtime::Animation& a = *r.animation;
    const std::vector<std::string>& names = controls::VisemeNames();
    if (c.visemes.rows() != a.frames() || c.visemes.cols() != static_cast<Eigen::Index>(names.size()))
      Fail("visemes: {} x {} weights for {} frames of {} visemes", c.visemes.rows(), c.visemes.cols(), a.frames(),
           names.size());
    if (!c.visemes.allFinite()) Fail("visemes hold NaN or Inf");
    std::string buf;
    auto it = std::back_inserter(buf);
    for (int k = 0; k < a.frames(); ++k) {
      fmt::format_to(it, "{},{:.6f}", first + k, a.time(first + k));
      for (Eigen::Index j = 0; j < c.visemes.cols(); ++j) {
        buf += ',';
        AppendFixed(buf, c.visemes(k, j) + 0.0, 4);  // "{:.4f}", faster (core/fixed_format.h)
      }
      buf += '\n';
      if (buf.size() > (1 << 16)) {  // streamed: an hour is never held as text
        out_ << buf;
        buf.clear();
      }
    }
    out_ << buf;
  }
  void Finish(const ExportRequest&) override {}

 private:
  std::ostream& out_;
};

class VisemesCsvFormat final : public BlockFormat {
 public:
  std::string name() const override { return "visemes-csv"; }
  std::vector<std::string> extensions() const override { return {".visemes.csv"}; }
  Needs needs() const override { return {.controls = controls::kMouth}; }
  std::unique_ptr<FrameWriter> Open(const ExportRequest&, std::int64_t, std::ostream& out) const override {
    return std::make_unique<VisemesCsvWriter>(out);
  }
};

}  // namespace

std::shared_ptr<const Format> MakeVisemesCsvFormat() { return std::make_shared<VisemesCsvFormat>(); }

}  // namespace vox::exporting
