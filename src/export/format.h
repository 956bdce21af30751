// The one exporter interface every output format implements (TR-98-20 §2.4: the synthesised
// motion handed to whatever shows it), and what a format is given. A format is one file in
// src/export/ (the MP4 previews: src/preview/mp4_format.cpp, in libvoxface_train); the registry
// (export/registry.h) finds it by name or by a path's extension.
//
// The namespace is vox::exporting, not vox::export: `export` is a C++ keyword.
#pragma once

#include <filesystem>
#include <functional>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "controls/controls.h"
#include "core/progress.h"
#include "model/voxface_model.h"
#include "runtime/animate.h"

namespace vox::exporting {

// What a format reads besides the motion's points, states and times. The registry records it,
// so a caller computes the controls only for a format that asks for them (an hour of motion:
// the controls cost more than writing the points as CSV), fails early when the model or the
// audio is missing, and knows which formats need libvoxface_train.
struct Needs {
  bool model = false;  // the model (its reference face, face space, mesh)
  bool audio = false;  // the audio file itself (played or muxed in)
  // The groups of controls it reads (controls::ControlPart bits; 0: none).
  unsigned controls = 0;
  // Made by libvoxface_train (OpenCV, the tracker's reference frames, x264), which registers it
  // when loaded; libvoxface alone knows its name and says what is missing.
  bool training = false;
};

// Settings of particular formats, each read only by its own; the public voxface::ExportContext
// carries them (include/voxface/voxface.hpp says what each means and allows).
struct ExportSettings {
  std::string view = "2d";  // mp4: "2d" photo warp or "3d" head
  double yaw_degrees = 0;   // mp4, 3d: the sway's amplitude
  int width = 0;            // mp4: picture size; 0 x 0 the reference frame's
  int height = 0;
  std::string extended_shapes = "GHX";  // rhubarb-*: --extendedShapes, --datFrameRate,
  double dat_frame_rate = 24;           // --datUsePrestonBlair with Rhubarb's defaults
  bool dat_use_preston_blair = false;
};

// One motion to write. `controls(parts)` gives the controls with at least `parts` computed
// (computed once, when first asked for; a caller may share them between formats).
struct ExportRequest {
  const runtime::Animation* animation = nullptr;
  const model::VoxfaceModel* model = nullptr;  // null: none given
  std::string audio_path;                       // the input as given ("" or "-": none on disk)
  ExportSettings settings;
  std::function<const controls::Controls&(unsigned parts)> controls;
  // Told how far Write has got, by the formats that take long (the MP4 preview, per frame).
  ProgressReporter progress;
};

// One output written block by block as the motion is made (issue 24: an hour's motion is never
// held whole); what Format::Open gives for a format whose file grows frame by frame.
class FrameWriter {
 public:
  virtual ~FrameWriter();  // block_format.cpp: its one definition, libvoxface's
  // The motion's next frames, in order: block.animation holds frames [first, first + frames())
  // (its per-frame tables those rows; frame k of it is frame first + k of the motion),
  // block.controls(parts) their controls (without cues).
  virtual void Block(const ExportRequest& block, std::int64_t first) = 0;
  // After the last block. end.controls(controls::kMouth) holds every frame's `shapes` and the
  // motion's `cues` (its other tables may be empty); end.animation is the motion's head.
  virtual void Finish(const ExportRequest& end) = 0;
};

class Format {
 public:
  virtual ~Format() = default;
  virtual std::string name() const = 0;
  // Lower case, with the dot: {".json"}. The longest one a path ends with picks the format.
  virtual std::vector<std::string> extensions() const = 0;
  virtual Needs needs() const = 0;
  // Writes the motion to `path` whole or not at all (vox::AtomicFile); throws vox::Error naming
  // the path and the problem.
  virtual void Write(const ExportRequest& request, const std::filesystem::path& path) const = 0;
  // The same bytes to a stream, for text formats a caller pipes (`voxface lipsync` without -o
  // writes its cues to stdout, as Rhubarb does). By default: refused, naming the format.
  virtual void Stream(const ExportRequest& request, std::ostream& out) const;
  // A writer of the same bytes block by block to `out`, for `frames` frames in all; `head` is
  // the request with the motion's head (runtime::AnimationSink::Begin's: no per-frame motion).
  // Null (the default) for a format that needs the whole motion at once (the player page, the
  // glTF head, the MP4 previews): those are written by Write alone.
  virtual std::unique_ptr<FrameWriter> Open(const ExportRequest& head, std::int64_t frames, std::ostream& out) const;
  // Whether Open gives a writer (BlockFormat's), asked before the motion is made.
  // Defined in block_format.cpp, so the one definition is libvoxface's (libvoxface_train's
  // formats would otherwise compile an inline copy of their own).
  virtual bool blockwise() const;
};

// A format written block by block: Write and Stream are Open's writer given the whole motion as
// one block, so the two paths never write different bytes.
class BlockFormat : public Format {
 public:
  void Write(const ExportRequest& request, const std::filesystem::path& path) const override;
  void Stream(const ExportRequest& request, std::ostream& out) const override;
  std::unique_ptr<FrameWriter> Open(const ExportRequest& head, std::int64_t frames, std::ostream& out) const override = 0;
  bool blockwise() const override;
};

}  // namespace vox::exporting
