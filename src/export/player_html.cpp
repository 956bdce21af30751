// WritePlayerHtml: validates PlayerData, then streams the template with the data block in place
// of its marker. The data block is JSON inside <script type="application/json">, read by the
// page with JSON.parse. Its layout (all keys always present; docs/player.md):
//   {"version":1, "title":"...", "fps":25, "frames":T, "names":[P names], "edges":[a,b,a,b,...],
//    "points":[T*2P ints], "states":[T], "confidence":[T], "opening":[T],
//    "cues":[[start,end,"A"],...], "reference":{"png":"BASE64","points":[2P ints]} | null,
//    "audio":{"mime":"audio/wav","base64":"..."} | null}
// Points are hundredths of a pixel (0.01 px, below what a screen shows), each coordinate
// delta-coded along time from its exact rounded value, so there is no drift and the steady
// frames of an hour of motion cost a few characters per number. Confidence and opening are
// thousandths.
#include "export/player_html.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include <fmt/format.h>

#include "audio/wav_bytes.h"
#include "core/atomic_file.h"
#include "core/base64.h"
#include "core/error.h"
#include "core/file_format.h"
#include "core/mesh_edge.h"
#include "core/numeric.h"

namespace vox::exporting {
namespace {

// Points farther than this from the origin are not face pixels: a sign of a units mix-up, and
// the bound keeps hundredths of a pixel far inside the integers a JS number holds exactly (2^53).
constexpr double kMaxCoordinate = 1e7;

struct Sizes {
  Eigen::Index frames = 0;
  Eigen::Index points = 0;
};

Sizes Validate(const PlayerData& d) {
  if (!std::isfinite(d.fps) || d.fps <= 0) Fail("player: fps must be positive and finite, got {}", d.fps);
  const auto P = static_cast<Eigen::Index>(d.point_names.size());
  const Eigen::Index T = d.points.rows();
  if (P == 0) Fail("player: no point names");
  if (T == 0) Fail("player: no frames");
  if (d.points.cols() != 2 * P)
    Fail("player: points have {} columns, expected 2 x {} point names", d.points.cols(), P);
  RequireFinite(d.points, "player: points");
  if (d.points.cwiseAbs().maxCoeff() > kMaxCoordinate)
    Fail("player: points exceed {} px in magnitude", kMaxCoordinate);
  if (static_cast<Eigen::Index>(d.states.size()) != T)
    Fail("player: {} states for {} frames", d.states.size(), T);
  if (d.confidence.size() != T) Fail("player: {} confidence values for {} frames", d.confidence.size(), T);
  if (d.mouth_opening.size() != T)
    Fail("player: {} mouth opening values for {} frames", d.mouth_opening.size(), T);
  RequireFinite(d.confidence, "player: confidence");
  RequireFinite(d.mouth_opening, "player: mouth opening");
  for (Eigen::Index t = 0; t < T; ++t)
    if (d.states[t] < 0) Fail("player: negative state {} at frame {}", d.states[t], t);
  for (const auto& [a, b] : d.edges)
    if (a < 0 || b < 0 || a >= P || b >= P || a == b)
      Fail("player: edge {}-{} is not between two of {} points", a, b, P);
  double previous_end = 0;
  for (std::size_t i = 0; i < d.cues.size(); ++i) {
    const PlayerCue& c = d.cues[i];
    if (!std::isfinite(c.start) || !std::isfinite(c.end) || c.start < 0 || c.end < c.start ||
        c.start < previous_end - 1e-9)
      Fail("player: cue {} ({} to {} s) is not in time order", i, c.start, c.end);
    if (std::string_view("ABCDEFGHX").find(c.shape) == std::string_view::npos)
      Fail("player: cue {} has shape '{}', not one of A-H, X", i, c.shape);
    previous_end = c.end;
  }
  if (!d.reference_png.empty()) {
    static constexpr std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (d.reference_png.size() < 8 || !std::equal(kPngSignature, kPngSignature + 8, d.reference_png.begin()))
      Fail("player: the reference image is not a PNG");
    if (d.reference_points.rows() != P || d.reference_points.cols() != 2)
      Fail("player: reference points are {} x {}, expected {} x 2", d.reference_points.rows(),
           d.reference_points.cols(), P);
    RequireFinite(d.reference_points, "player: reference points");
    if (d.reference_points.cwiseAbs().maxCoeff() > kMaxCoordinate)
      Fail("player: reference points exceed {} px in magnitude", kMaxCoordinate);
  }
  if (!d.audio_bytes.empty()) {
    // type/subtype with optional parameters ("audio/ogg;codecs=opus"): the page's Blob type,
    // which the browser uses to pick a decoder.
    const std::string& m = d.audio_mime;
    const bool token =
        m.find('/') != std::string::npos && m.front() != '/' &&
        m.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789/+-.;=") ==
            std::string::npos;
    if (!token) Fail("player: audio MIME type '{}' is not of the form type/subtype", m);
  }
  return {T, P};
}

// Buffers small writes (millions of numbers for an hour) into few ostream writes.
class Sink {
 public:
  explicit Sink(std::ostream& out) : out_(out) { buf_.reserve(kFlushAt + 64); }
  ~Sink() { Flush(); }
  Sink(const Sink&) = delete;
  Sink& operator=(const Sink&) = delete;

  void Raw(std::string_view s) {
    buf_ += s;
    if (buf_.size() >= kFlushAt) Flush();
  }
  void Int(long long v) {
    char tmp[24];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    Raw({tmp, static_cast<std::size_t>(r.ptr - tmp)});
  }
  // Shortest text that reads back as the same double.
  void Real(double v) { Raw(fmt::format("{}", v)); }
  // A JSON string safe inside <script>: '<', '>' and '&' as \u escapes, so no "</script>",
  // "<!--" or "<script" can end or confuse the element whatever the title holds.
  void String(std::string_view s) {
    Raw("\"");
    for (const char ch : s) {
      const auto u = static_cast<unsigned char>(ch);
      if (ch == '"' || ch == '\\') {
        Raw(ch == '"' ? "\\\"" : "\\\\");
      } else if (u < 0x20 || ch == '<' || ch == '>' || ch == '&') {
        Raw(fmt::format("\\u{:04x}", u));
      } else {
        buf_ += ch;
      }
    }
    Raw("\"");
  }
  void Flush() {
    out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }
  std::ostream& stream() {
    Flush();
    return out_;
  }

 private:
  static constexpr std::size_t kFlushAt = 1 << 16;
  std::ostream& out_;
  std::string buf_;
};

long long Centipixels(double v) { return std::llround(v * 100); }
long long Thousandths(double v) { return std::llround(std::clamp(v, 0.0, 1.0) * 1000); }

void WriteData(const PlayerData& d, Sizes n, Sink& s) {
  s.Raw("{\"version\":1,\"title\":");
  s.String(d.title);
  s.Raw(",\"fps\":");
  s.Real(d.fps);
  s.Raw(",\"frames\":");
  s.Int(n.frames);
  s.Raw(",\"names\":[");
  for (std::size_t i = 0; i < d.point_names.size(); ++i) {
    if (i) s.Raw(",");
    s.String(d.point_names[i]);
  }
  s.Raw("],\"edges\":[");
  for (std::size_t i = 0; i < d.edges.size(); ++i) {
    if (i) s.Raw(",");
    s.Int(d.edges[i].first);
    s.Raw(",");
    s.Int(d.edges[i].second);
  }
  s.Raw("],\"points\":[");
  for (Eigen::Index t = 0; t < n.frames; ++t) {
    for (Eigen::Index c = 0; c < 2 * n.points; ++c) {
      if (t || c) s.Raw(",");
      s.Int(Centipixels(d.points(t, c)) - (t ? Centipixels(d.points(t - 1, c)) : 0));
    }
    s.Raw("\n");  // one frame a line: the file stays readable by line-oriented tools
  }
  const auto per_frame = [&](const char* key, auto value) {
    s.Raw(fmt::format("],\"{}\":[", key));
    for (Eigen::Index t = 0; t < n.frames; ++t) {
      if (t) s.Raw(",");
      s.Int(value(t));
    }
  };
  per_frame("states", [&](Eigen::Index t) { return d.states[t]; });
  per_frame("confidence", [&](Eigen::Index t) { return Thousandths(d.confidence[t]); });
  per_frame("opening", [&](Eigen::Index t) { return Thousandths(d.mouth_opening[t]); });
  s.Raw("],\"cues\":[");
  for (std::size_t i = 0; i < d.cues.size(); ++i) {
    s.Raw(i ? ",[" : "[");
    s.Real(d.cues[i].start);
    s.Raw(",");
    s.Real(d.cues[i].end);
    s.Raw(fmt::format(",\"{}\"]", d.cues[i].shape));
  }
  s.Raw("],\n\"reference\":");
  if (d.reference_png.empty()) {
    s.Raw("null");
  } else {
    s.Raw("{\"png\":\"");
    WriteBase64(d.reference_png, s.stream());
    s.Raw("\",\"points\":[");
    for (Eigen::Index i = 0; i < n.points; ++i) {
      s.Raw(i ? "," : "");
      s.Int(Centipixels(d.reference_points(i, 0)));
      s.Raw(",");
      s.Int(Centipixels(d.reference_points(i, 1)));
    }
    s.Raw("]}");
  }
  s.Raw(",\n\"audio\":");
  if (d.audio_bytes.empty()) {
    s.Raw("null");
  } else {
    s.Raw("{\"mime\":");
    s.String(d.audio_mime);
    s.Raw(",\"base64\":\"");
    WriteBase64(d.audio_bytes, s.stream());
    s.Raw("\"}");
  }
  s.Raw("}");
}

}  // namespace

void WritePlayerHtml(const PlayerData& data, std::ostream& out) {
  const Sizes n = Validate(data);
  const std::string_view page = PlayerTemplate();
  const std::size_t at = page.find(kPlayerDataMarker);
  // The template is ours: a missing or doubled marker is a build defect, not a user error.
  VOX_ASSERT(at != std::string_view::npos && page.find(kPlayerDataMarker, at + 1) == std::string_view::npos);
  Sink sink(out);
  sink.Raw(page.substr(0, at));
  WriteData(data, n, sink);
  sink.Raw(page.substr(at + kPlayerDataMarker.size()));
  sink.Flush();
  if (!out) Fail("player: writing the page failed");
}

namespace {

// Extension -> the MIME type Chromium and Firefox play from a data: URI.
const std::map<std::string, std::string>& PlayableTypes() {
  static const std::map<std::string, std::string> t = {
      {".wav", "audio/wav"},   {".mp3", "audio/mpeg"}, {".ogg", "audio/ogg"},  {".oga", "audio/ogg"},
      {".opus", "audio/ogg"},  {".flac", "audio/flac"}, {".m4a", "audio/mp4"}, {".aac", "audio/aac"},
      {".webm", "audio/webm"}};
  return t;
}

// "html" (`-o out.html`): one self-contained page with the model's reference face warped by the
// motion, the timelines and the input's own audio. A file browsers play (WAV, MP3, Ogg, Opus,
// FLAC, AAC/M4A, WebM) goes in as it is, so the page carries the input's rate and channels
// unchanged; anything else (a video's sound, raw PCM) is decoded at its own rate and channels and
// carried as 16-bit WAV.
class PlayerFormat final : public Format {
 public:
  std::string name() const override { return "html"; }
  std::vector<std::string> extensions() const override { return {".html", ".htm"}; }
  Needs needs() const override { return {.model = true, .audio = true, .controls = controls::kMouth}; }
  void Write(const ExportRequest& r, const std::filesystem::path& path) const override {
    if (r.model == nullptr) Fail("{}: the player page needs the model (its reference face)", path.string());
    const model::VoxfaceModel& m = *r.model;
    const runtime::Animation& a = *r.animation;
    const controls::Controls& c = r.controls(controls::kMouth);
    PlayerData d;
    d.title = r.audio_path.empty() ? "voxface" : std::filesystem::path(r.audio_path).filename().string();
    d.fps = a.frame_rate.value();
    d.point_names = a.point_names;
    for (const MeshEdge& e : m.mesh_edges) d.edges.emplace_back(e.a, e.b);
    d.points = a.points;
    d.states = a.states;
    d.confidence = a.confidence;
    d.mouth_opening = c.opening;
    for (const controls::MouthCue& q : c.cues) d.cues.push_back({q.start, q.end, controls::MouthShapeLetter(q.shape)});
    d.reference_png = m.reference_png;
    d.reference_points = m.reference_points;
    if (!r.audio_path.empty() && r.audio_path != "-") {
      const auto type = PlayableTypes().find(LowerExtension(r.audio_path));
      if (type != PlayableTypes().end()) {
        d.audio_mime = type->second;
        const std::string bytes = ReadFile(r.audio_path);
        d.audio_bytes.assign(bytes.begin(), bytes.end());
      } else {
        d.audio_mime = "audio/wav";
        d.audio_bytes = audio::NativeWavBytes(r.audio_path);
      }
    }
    AtomicFile file(path);
    WritePlayerHtml(d, file.stream());
    file.Commit();
  }
};

}  // namespace

std::shared_ptr<const Format> MakePlayerFormat() { return std::make_shared<PlayerFormat>(); }

}  // namespace vox::exporting
