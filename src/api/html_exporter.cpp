// The browser player as an exporter (`-o out.html`, web/player_html.h): one self-contained page
// with the model's reference face warped by the motion, the timelines and the input's own audio.
// A file browsers play (WAV, MP3, Ogg, Opus, FLAC, AAC/M4A, WebM) goes in as it is, so the page
// carries the input's rate and channels unchanged; anything else (a video's sound, raw PCM) is
// decoded at its own rate and channels and carried as 16-bit WAV.
#include <map>

#include "api/api_impl.h"
#include "audio/wav_bytes.h"
#include "core/atomic_file.h"
#include "core/file_format.h"
#include "web/player_html.h"

namespace voxface {
namespace {

// Extension -> the MIME type Chromium and Firefox play from a data: URI.
const std::map<std::string, std::string>& PlayableTypes() {
  static const std::map<std::string, std::string> t = {
      {".wav", "audio/wav"},   {".mp3", "audio/mpeg"}, {".ogg", "audio/ogg"},  {".oga", "audio/ogg"},
      {".opus", "audio/ogg"},  {".flac", "audio/flac"}, {".m4a", "audio/mp4"}, {".aac", "audio/aac"},
      {".webm", "audio/webm"}};
  return t;
}

class HtmlExporter final : public Exporter {
 public:
  std::string name() const override { return "html"; }
  std::vector<std::string> extensions() const override { return {".html", ".htm"}; }
  void Write(const Motion& motion, const ExportContext& context, const std::string& path) const override {
    detail::Guard([&] {
      if (context.model == nullptr) vox::Fail("{}: the player page needs the model (its reference face)", path);
      const vox::model::VoxfaceModel& m = context.model->impl().model;
      const vox::runtime::Animation& a = motion.impl().animation;
      const vox::controls::Controls& c = motion.impl().controls;
      vox::web::PlayerData d;
      d.title = context.audio_path.empty() ? "voxface" : std::filesystem::path(context.audio_path).filename().string();
      d.fps = a.frame_rate.value();
      d.point_names = a.point_names;
      for (const vox::MeshEdge& e : m.mesh_edges) d.edges.emplace_back(e.a, e.b);
      d.points = a.points;
      d.states = a.states;
      d.confidence = a.confidence;
      d.mouth_opening = c.opening;
      for (const vox::controls::MouthCue& q : c.cues)
        d.cues.push_back({q.start, q.end, vox::controls::MouthShapeLetter(q.shape)});
      d.reference_png = m.reference_png;
      d.reference_points = m.reference_points;
      if (!context.audio_path.empty() && context.audio_path != "-") {
        const auto type = PlayableTypes().find(vox::LowerExtension(context.audio_path));
        if (type != PlayableTypes().end()) {
          d.audio_mime = type->second;
          const std::string bytes = vox::ReadFile(context.audio_path);
          d.audio_bytes.assign(bytes.begin(), bytes.end());
        } else {
          d.audio_mime = "audio/wav";
          d.audio_bytes = vox::audio::NativeWavBytes(context.audio_path);
        }
      }
      vox::AtomicFile file(path);
      vox::web::WritePlayerHtml(d, file.stream());
      file.Commit();
    });
  }
};

}  // namespace

namespace detail {
std::shared_ptr<const Exporter> MakeHtmlExporter() { return std::make_shared<HtmlExporter>(); }
}  // namespace detail

}  // namespace voxface
