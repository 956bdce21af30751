// The formats libvoxface writes, one line each: a new format is its file in src/export/ and a
// line here (docs/DEVELOPING.md "Adding an output format").
#include <memory>
#include <vector>

#include "core/error.h"
#include "export/controls_files.h"
#include "export/head_gltf.h"
#include "export/motion_files.h"
#include "export/player_html.h"
#include "export/registry.h"
#include "export/rhubarb_files.h"

namespace vox::exporting {

// Formats that are one file and nothing else (no writer other code calls): declared here only.
std::shared_ptr<const Format> MakeVisemesCsvFormat();  // visemes_csv.cpp

namespace {

// The MP4 previews (2D warp or 3D head) need OpenCV and x264, so libvoxface_train makes them
// (src/preview/mp4_format.cpp) and replaces this when it is loaded. Without it the name is still
// known, and the error says what to link instead of calling .mp4 an unknown format.
class Mp4WithoutTraining final : public Format {
 public:
  std::string name() const override { return "mp4"; }
  std::vector<std::string> extensions() const override { return {".mp4", ".3d.mp4"}; }
  Needs needs() const override { return {.model = true, .audio = true, .training = true}; }
  void Write(const ExportRequest&, const std::filesystem::path& path) const override {
    Fail("{}: the MP4 preview is made by libvoxface_train (link voxface::train, or use the voxface CLI)",
         path.string());
  }
};

}  // namespace

std::vector<std::shared_ptr<const Format>> BuiltinFormats() {
  return {
      MakeMotionJsonFormat(),     // json: points, states, confidence and every control
      MakeMotionCsvFormat(),      // csv: the points alone
      MakeControlsJsonFormat(),   // controls-json: blendshapes, visemes, action units, cues
      MakeLiveLinkCsvFormat(),    // controls-csv: ARKit blendshapes as Live Link Face writes them
      MakeVisemesCsvFormat(),     // visemes-csv: the 15 OVRLipSync visemes per frame
      MakeRhubarbTsvFormat(),     // rhubarb-tsv, -xml, -json, -dat: Rhubarb Lip Sync's cue files
      MakeRhubarbXmlFormat(),
      MakeRhubarbJsonFormat(),
      MakeRhubarbDatFormat(),
      MakePlayerFormat(),         // html: the browser player
      MakeGltfFormat(true),       // glb / gltf: the 3D head with morph targets
      MakeGltfFormat(false),
      std::make_shared<Mp4WithoutTraining>(),  // mp4: libvoxface_train's
  };
}

}  // namespace vox::exporting
