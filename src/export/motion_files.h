// The synthesised motion as `voxface animate` writes it (formats "json" and "csv"):
//   JSON {"fps": 25, "point_names": [...], "frames": [{"frame": 0, "time": 0, "state": 3,
//         "confidence": 0.98, "points": {"NAME": [x, y], ...}, "controls": {...}}, ...]}
//   CSV  frame,time,state,confidence,NAME_x,NAME_y,...   (one row per frame)
// Frame t is at t / fps seconds (glossary.h); points in the model's face pixels (3 decimals),
// time in seconds (6 decimals), confidence to 6 significant digits. Rows are streamed, so an
// hour of motion is never held as text. motion_json.cpp and motion_csv.cpp: one format each.
#pragma once

#include <memory>
#include <ostream>

#include "controls/controls.h"
#include "export/format.h"
#include "runtime/animate.h"

namespace vox::exporting {

// Throws vox::Error when the animation's tables disagree or hold NaN or Inf.
void CheckMotion(const runtime::Animation& animation);

// With `controls`, the JSON also carries the control names and Rhubarb cues at the top and each
// frame's controls under "controls" (export/controls_files.h); the CSV is points only.
void WriteMotionJson(const runtime::Animation& animation, std::ostream& out,
                     const controls::Controls* controls = nullptr);
void WriteMotionCsv(const runtime::Animation& animation, std::ostream& out);

std::shared_ptr<const Format> MakeMotionJsonFormat();
std::shared_ptr<const Format> MakeMotionCsvFormat();

}  // namespace vox::exporting
