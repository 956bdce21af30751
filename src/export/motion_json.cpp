#include "export/motion_files.h"

#include <iterator>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/fixed_format.h"
#include "export/controls_files.h"

namespace vox::exporting {
namespace {

// A name as a JSON string literal (quotes and escapes by nlohmann).
std::string Quoted(const std::string& s) { return nlohmann::json(s).dump(); }

}  // namespace

void CheckMotion(const runtime::Animation& a) {
  const auto t = static_cast<std::size_t>(a.points.rows());
  if (a.points.cols() != 2 * static_cast<Eigen::Index>(a.point_names.size()) ||
      a.states.size() != t || static_cast<std::size_t>(a.confidence.size()) != t)
    Fail("motion: {} frames of {} coordinates, {} states, {} confidences and {} point names "
         "disagree", a.points.rows(), a.points.cols(), a.states.size(), a.confidence.size(),
         a.point_names.size());
  if (!a.points.allFinite() || !a.confidence.allFinite()) Fail("motion holds NaN or Inf");
}

namespace {

// The motion JSON block by block: the names first, then each block's frames, then the cues,
// which are timed over every frame's shape (so they come last; a JSON reader keys by name).
class MotionJsonWriter {
 public:
  MotionJsonWriter(const runtime::Animation& head, bool with_controls, std::ostream& out)
      : out_(out), with_controls_(with_controls) {
    auto it = std::back_inserter(buf_);
    fmt::format_to(it, "{{\"fps\": {}, \"point_names\": [", static_cast<double>(head.frame_rate.num) / head.frame_rate.den);
    for (std::size_t p = 0; p < head.point_names.size(); ++p)
      fmt::format_to(it, "{}{}", p ? ", " : "", Quoted(head.point_names[p]));
    buf_ += "],\n";
    for (const std::string& n : head.point_names) keys_.push_back(Quoted(n));
  }
  // `a` already through CheckMotion (by the caller, before its controls are computed from it).
  void Block(const runtime::Animation& a, std::int64_t first, const controls::Controls* c) {
    if (with_controls_ && (c == nullptr || c->opening.size() != a.frames()))
      Fail("motion: {} frames of controls for {} frames of points", c ? c->opening.size() : 0, a.frames());
    if (a.point_names.size() != keys_.size()) Fail("motion: {} point names, the head's {}", a.point_names.size(), keys_.size());
    auto it = std::back_inserter(buf_);
    if (first == 0) {
      if (with_controls_) fmt::format_to(it, "{},\n", exporting::ControlNamesJson(*c));
      buf_ += "\"frames\": [";
    }
    for (int k = 0; k < a.frames(); ++k) {
      const std::int64_t t = first + k;
      fmt::format_to(it, "{}\n{{\"frame\": {}, \"time\": {:.6f}, \"state\": {}, \"confidence\": {:.6g}, "
                     "\"points\": {{", t ? "," : "", t, a.time(t), a.states[static_cast<std::size_t>(k)],
                     a.confidence(k));
      for (std::size_t p = 0; p < keys_.size(); ++p) {
        const auto col = static_cast<Eigen::Index>(2 * p);
        if (p) buf_ += ", ";
        buf_ += keys_[p];
        buf_ += ": [";
        AppendFixed(buf_, a.points(k, col), 3);  // "{:.3f}", faster (core/fixed_format.h)
        buf_ += ", ";
        AppendFixed(buf_, a.points(k, col + 1), 3);
        buf_ += ']';
      }
      buf_ += '}';
      if (with_controls_) fmt::format_to(it, ", \"controls\": {{{}}}", exporting::FrameControlsJson(*c, k));
      buf_ += '}';
      if (buf_.size() > (1 << 16)) {
        out_ << buf_;
        buf_.clear();
      }
    }
  }
  void Finish(const controls::Controls* c) {
    buf_ += "\n]";
    if (with_controls_) fmt::format_to(std::back_inserter(buf_), ",\n{}", exporting::MouthCuesJson(*c));
    buf_ += "}\n";
    out_ << buf_;
    buf_.clear();
  }

 private:
  std::ostream& out_;
  bool with_controls_;
  std::vector<std::string> keys_;
  std::string buf_;
};

}  // namespace

void WriteMotionJson(const runtime::Animation& a, std::ostream& out, const controls::Controls* c) {
  CheckMotion(a);
  MotionJsonWriter w(a, c != nullptr, out);
  w.Block(a, 0, c);
  w.Finish(c);
}

namespace {

// "json": the points with every control (controls/controls.h), `voxface animate -o x.json`.
class MotionJsonFormat final : public BlockFormat {
 public:
  std::string name() const override { return "json"; }
  std::vector<std::string> extensions() const override { return {".json"}; }
  Needs needs() const override { return {.controls = controls::kAllControls}; }
  std::unique_ptr<FrameWriter> Open(const ExportRequest& head, std::int64_t, std::ostream& out) const override {
    class Writer final : public FrameWriter {
     public:
      Writer(const runtime::Animation& head, std::ostream& out) : w_(head, true, out) {}
      void Block(const ExportRequest& r, std::int64_t first) override {
        CheckMotion(*r.animation);  // before its controls are computed from it
        w_.Block(*r.animation, first, &r.controls(controls::kAllControls));
      }
      void Finish(const ExportRequest& end) override { w_.Finish(&end.controls(controls::kMouth)); }

     private:
      MotionJsonWriter w_;
    };
    return std::make_unique<Writer>(*head.animation, out);
  }
};

}  // namespace

std::shared_ptr<const Format> MakeMotionJsonFormat() { return std::make_shared<MotionJsonFormat>(); }

}  // namespace vox::exporting
