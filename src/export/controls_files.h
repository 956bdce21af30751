// The controls (controls/controls.h) in the files animation tools read (controls_json.cpp,
// live_link_csv.cpp: one format each):
//   JSON  {"fps", "viseme_names", "blendshape_names", "undriven_blendshapes", "action_unit_names",
//          "mouth_cues": [{"start", "end", "value"}...], "frames": [{"frame", "time",
//          "mouth_shape", "opening", "voiced", "visemes": [15], "blendshapes": [52],
//          "action_units": [11]}...]}   (`voxface animate -o x.controls.json`; the motion JSON
//          carries the same per-frame block under "controls")
//   CSV   Live Link Face's layout (`-o x.controls.csv`): Timecode,BlendShapeCount, the 52 ARKit
//         shapes in PascalCase, then the head and eye rotations (written 0: the model's face is
//         registered, head motion removed), one row per frame; Timecode HH:MM:SS:FF.mmm.
#pragma once

#include <memory>
#include <ostream>
#include <string>

#include "controls/controls.h"
#include "export/format.h"

namespace vox::exporting {

// `"viseme_names": [...], "blendshape_names": [...], ...` (no braces), for a JSON object.
std::string ControlNamesJson(const controls::Controls& c);
// `"mouth_cues": [...]`.
std::string MouthCuesJson(const controls::Controls& c);
// `"mouth_shape": "C", "opening": ..., "visemes": [...], ...` of frame t.
std::string FrameControlsJson(const controls::Controls& c, int t);

void WriteControlsJson(const controls::Controls& c, double fps, std::ostream& out);
void WriteLiveLinkCsv(const controls::Controls& c, double fps, std::ostream& out);

// Live Link Face's timecode of frame t at `fps`: hours, minutes, seconds, the frame within its
// second, and the sub-frame as thousandths ("00:00:01:07.000").
std::string LiveLinkTimecode(int t, double fps);

std::shared_ptr<const Format> MakeControlsJsonFormat();
std::shared_ptr<const Format> MakeLiveLinkCsvFormat();

}  // namespace vox::exporting
