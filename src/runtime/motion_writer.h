// Writes an Animation (animate.h) as the synthesised motion that `voxface animate` outputs:
//   JSON {"fps": 25, "point_names": [...], "frames": [{"frame": 0, "time": 0, "state": 3,
//         "confidence": 0.98, "points": {"NAME": [x, y], ...}, "controls": {...}}, ...]}
//   CSV  frame,time,state,confidence,NAME_x,NAME_y,...   (one row per frame)
// Frame t is at t / fps seconds (glossary.h); points in the model's face pixels (3 decimals),
// time in seconds (6 decimals), confidence to 6 significant digits. Rows are streamed, so an
// hour of motion is never held as text; the file is written atomically.
#pragma once

#include <filesystem>
#include <ostream>

#include "controls/controls.h"
#include "runtime/animate.h"

namespace vox::runtime {

enum class MotionFormat { kJson, kCsv };

// From the extension (.json / .csv, case-insensitive); throws vox::Error naming the path.
MotionFormat MotionFormatForPath(const std::filesystem::path& path);

// With `controls`, the JSON also carries the control names and Rhubarb cues at the top and each
// frame's controls under "controls" (controls/controls_writer.h); the CSV is points only.
void WriteMotionJson(const Animation& animation, std::ostream& out, const controls::Controls* controls = nullptr);
void WriteMotionCsv(const Animation& animation, std::ostream& out);
// Through vox::AtomicFile: a failure leaves no file at `path`.
void WriteMotion(const Animation& animation, const std::filesystem::path& path, MotionFormat format,
                 const controls::Controls* controls = nullptr);

}  // namespace vox::runtime
