// The controls (controls.h) in the files animation tools read:
//   JSON  {"fps", "viseme_names", "blendshape_names", "undriven_blendshapes", "action_unit_names",
//          "mouth_cues": [{"start", "end", "value"}...], "frames": [{"frame", "time",
//          "mouth_shape", "opening", "voiced", "visemes": [15], "blendshapes": [52],
//          "action_units": [11]}...]}   (`voxface animate -o x.controls.json`; the motion JSON
//          carries the same per-frame block under "controls")
//   CSV   Live Link Face's layout (`-o x.controls.csv`): Timecode,BlendShapeCount, the 52 ARKit
//         shapes in PascalCase, then the head and eye rotations (written 0: the model's face is
//         registered, head motion removed), one row per frame; Timecode HH:MM:SS:FF.mmm.
#pragma once

#include <ostream>
#include <string>

#include "controls/controls.h"

namespace vox::controls {

// `"viseme_names": [...], "blendshape_names": [...], ...` (no braces), for a JSON object.
std::string ControlNamesJson(const Controls& c);
// `"mouth_cues": [...]`.
std::string MouthCuesJson(const Controls& c);
// `"mouth_shape": "C", "opening": ..., "visemes": [...], ...` of frame t.
std::string FrameControlsJson(const Controls& c, int t);

void WriteControlsJson(const Controls& c, double fps, std::ostream& out);
void WriteLiveLinkCsv(const Controls& c, double fps, std::ostream& out);

// Live Link Face's timecode of frame t at `fps`: hours, minutes, seconds, the frame within its
// second, and the sub-frame as thousandths ("00:00:01:07.000").
std::string LiveLinkTimecode(int t, double fps);

}  // namespace vox::controls
