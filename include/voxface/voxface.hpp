// voxface: voice-driven facial animation (Brand & Shan, MERL TR-98-20). The public C++ API of
// the runtime library (libvoxface): load a trained model, turn speech audio into facial motion,
// write it in a format other tools read. No Eigen, OpenCV or FFmpeg type appears here; every
// class holds its state behind a pointer, so the library can change without breaking callers.
//
//   voxface::Model model = voxface::Model::Default();        // or Model::Load("speaker.vxf")
//   voxface::Animator animator(model);
//   voxface::Motion motion = animator.AnimateFile("speech.wav");
//   voxface::Export(motion, "speech.json");                   // or .csv
//
// Conventions (as docs/api.md): frames are 0-based and frame t is at t * fps.den / fps.num
// seconds; points are in the model's registered face pixels, in the order of point_names();
// every error is a voxface::Error whose message names the file or option and the problem.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "voxface/export.h"

namespace voxface {

// The library's version, "MAJOR.MINOR.PATCH".
VOXFACE_API std::string Version();

// Every failure the library reports: bad input, a missing or corrupt file, an invalid option.
// what() is one line, its context chained outermost first ("speech.wav: audio is 0.010 s long,
// shorter than one frame").
class VOXFACE_API Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what);
};

// The caller's mistake rather than the input's: an option out of range, options that contradict
// each other or one that would be ignored (a turn with no 3D head to turn). Thrown before any
// input is read; `voxface` exits 2 on it, with a usage error line, and 1 on any other Error.
class VOXFACE_API UsageError : public Error {
 public:
  explicit UsageError(const std::string& what);
};

// Progress messages (what `voxface` prints to stderr). By default they go to stderr; a callback
// receives them instead, one line each, never concurrently. An empty callback restores stderr.
enum class LogLevel { kQuiet = 0, kInfo = 1, kDebug = 2 };
using LogCallback = std::function<void(LogLevel level, const std::string& message)>;
VOXFACE_API void SetLogCallback(LogCallback callback);
// Messages above this level are not produced at all (default kInfo).
VOXFACE_API void SetLogLevel(LogLevel level);

// Every output is written to "<output>.tmp-<pid>" and renamed into place when complete. This
// installs handlers for SIGINT, SIGTERM and SIGHUP that remove the temporaries being written
// and then end the process as the signal would have (the CLI calls it first thing). An
// application with its own handlers should not call it.
VOXFACE_API void RemoveTemporariesOnSignals();
VOXFACE_API LogLevel GetLogLevel();
// Sends one line through the library's log (to the callback, or stderr) unless `level` is above
// the current one: an application's messages then share the library's stream.
VOXFACE_API void Log(LogLevel level, const std::string& message);

// How far a long call has got, for a progress bar: the calls that take a ProgressCallback
// (Animator::AnimateFile, ExportContext::progress; Track, WriteTrackOverlay, Train and Evaluate
// in train.hpp; WriteFeatures in features.hpp) go through stages, "analysing speech.wav",
// "recognising phones", "synthesising", "writing speech.mp4", each reporting `done` of `total`
// units from 0 up to total as it goes. Reports come often (every block of frames), on the
// calling thread or, one at a time, from the library's worker threads: a callback returns
// quickly and throttles its own drawing. Throwing from it abandons the call with that exception
// (outputs are not left half-written).
struct Progress {
  std::string stage;  // what is being done, for showing ("writing speech.mp4")
  std::string unit;   // what `done` counts: "frames" (of the motion or the video), "clips"
  int64_t done = 0;
  int64_t total = 0;  // 0 when the stage cannot know it in advance (audio without a length)
};
using ProgressCallback = std::function<void(const Progress& progress)>;

// A frame rate as an exact ratio (25/1, 30000/1001).
struct FrameRate {
  int64_t num = 25;
  int64_t den = 1;
  double value() const { return static_cast<double>(num) / static_cast<double>(den); }
};

// A trained model (`voxface train` writes one). Cheap to copy: copies share the loaded data.
class VOXFACE_API Model {
 public:
  // Reads a .vxf file; throws Error naming `path` when it is missing, truncated or corrupt.
  static Model Load(const std::string& path);
  // The same from bytes in memory; `name` is used in error messages.
  static Model FromBytes(const void* data, std::size_t size, const std::string& name = "<memory>");
  // The default model embedded in the library (trained on GRID speaker 1; credit in the model's
  // provenance and models/ATTRIBUTION.md).
  static Model Default();

  // Where the model came from: its path, the name given to FromBytes, or "<default>".
  const std::string& name() const;
  FrameRate fps() const;
  // The P tracked points the motion gives, in column order ("lip_inner_upper_mid", ...).
  const std::vector<std::string>& point_names() const;
  // The face space's dimension K (the coefficients Motion carries per frame).
  int components() const;
  // The vocal HMM's state count.
  int states() const;
  // How it was trained (clips, options, software) as a JSON text.
  std::string provenance_json() const;

  // The model adapted to one voice from recordings of it (any files the library decodes, 2 s of
  // voiced speech at least): a vocal-tract-length warp from the voice's median pitch against the
  // model's speaker's, then an affine transform of its audio features fitted by likelihood under
  // that warp (fMLLR), both of which every Animator of the adapted model applies; the face is
  // this model's. Throws Error for too little voiced speech (the message gives the minimum), a file
  // that does not decode, or a model trained before it recorded its speaker's pitch.
  Model AdaptedTo(const std::vector<std::string>& audio_paths) const;
  // The warp the model applies to every input (1: none; AdaptedTo stores one).
  double warp() const;
  // Whether the vocal HMM hears the phonetic stream (`voxface train --phonetic`; the default
  // model does): only then do AnimateOptions::phonetic, phonetic_weight and transcript matter.
  bool phonetic() const;

  // Writes the model as a .vxf file (replacing `path` only once the whole file is written).
  void Save(const std::string& path) const;
  // The .vxf file's bytes (what Save writes; FromBytes reads them back).
  std::string ToBytes() const;

  // The libraries' own (the type is opaque to callers).
  struct Impl;
  const Impl& impl() const { return *impl_; }
  explicit Model(std::shared_ptr<const Impl> impl);

 private:
  std::shared_ptr<const Impl> impl_;
};

// How the motion is synthesised.
struct AnimateOptions {
  // true (the default): the posterior-weighted trajectory, which follows the real mouth better on
  // held-out speech, other voices and channels; false: eq. 3 through the Viterbi state path
  // (TR-98-20 §2.3).
  bool soft = true;
  // How strongly each frame's velocity is held to its state's (eq. 3's velocity term); 1 as
  // trained.
  double velocity_weight = 1.0;
  // Scale of the motion about the rest face: 1 as learned, 2 twice as large; in (0, 10].
  double gain = 1.0;
  // Vocal-tract-length normalisation: every frequency of the voice (pitch and formants) scaled
  // by `warp` before analysis; 1 as recorded, in [0.8, 1.25]. Below 1 suits a voice with a
  // shorter vocal tract (higher formants) than the model's speaker.
  double warp = 1.0;
  // true: adapted to the input's voice from its first minute: the warp from its median pitch
  // against the model's speaker's (VTLN), then an fMLLR transform of its features by the model's
  // likelihood (inputs of 2 s or more); `warp` and an adapted model's own are then ignored.
  bool adapt = false;
  // true: each frame's features normalised by the audio so far (5 s memory), as a live stream
  // must be, instead of by the whole utterance's (the model's own training form).
  bool running_normalization = false;
  // For a model trained with the phonetic stream (`voxface train --phonetic`, the default
  // model): true uses it; false leaves it out (each state's audio Gaussian marginalised to the
  // acoustic features), ~20x faster and as accurate as a model without the stream. Models
  // without it ignore this.
  bool phonetic = true;
  // The phonetic stream's weight against the acoustic features, in [0, 1] (the stream exponent
  // of multi-stream HMMs): 1 the joint density, 0 the acoustic features alone.
  double phonetic_weight = 1.0;
  // What the speech says, when known (a dialog line, a script): the phonetic stream is aligned
  // to these words instead of hearing free phones. Models without the stream do not use it.
  std::string transcript{};
};

// Throws UsageError naming the first option out of range (gain 0, warp 2, ...): what the
// Animator's constructor checks, without a model.
VOXFACE_API void CheckAnimateOptions(const AnimateOptions& options);

// Synthesised facial motion: T frames of P named points, with the vocal state, its posterior
// probability and the face-space coefficients of every frame.
class VOXFACE_API Motion {
 public:
  Motion();
  ~Motion();
  Motion(const Motion& other);
  Motion(Motion&& other) noexcept;
  Motion& operator=(const Motion& other);
  Motion& operator=(Motion&& other) noexcept;

  int frames() const;
  FrameRate fps() const;
  double time(int frame) const;
  const std::vector<std::string>& point_names() const;
  int point_count() const;
  double x(int frame, int point) const;
  double y(int frame, int point) const;
  // Every position as T x P x 2, row-major ([t][p][x or y]).
  std::vector<double> points() const;
  int state(int frame) const;
  const std::vector<int>& states() const;
  // P(state(t) | the whole audio), in [0, 1].
  double confidence(int frame) const;
  std::vector<double> confidences() const;
  // The face-space (PCA) trajectory, T x K row-major: deviations from the model's rest face.
  int components() const;
  double coefficient(int frame, int component) const;
  std::vector<double> coefficients() const;
  // The audio analysed: samples at sample_rate() (16 kHz mono after resampling).
  int64_t samples() const;
  int sample_rate() const;

  // Controls other animation tools read, from the motion (docs/controls.md). Per frame, as
  // row-major frames x names arrays:
  // - ARKit's 52 blendshapes under Apple's names, in [0, 1] (0 = the speaker's rest, 1 = the
  //   training data's 99th percentile); those the points cannot drive are always 0 and listed;
  const std::vector<std::string>& blendshape_names() const;
  std::vector<double> blendshapes() const;
  const std::vector<std::string>& undriven_blendshapes() const;
  // - the 15 OVRLipSync visemes (sil, PP, FF, ...), weights summing to 1;
  const std::vector<std::string>& viseme_names() const;
  std::vector<double> visemes() const;
  // - FACS action units (TR-98-20 §2.4), least-squares activations in inter-ocular distances;
  const std::vector<std::string>& action_unit_names() const;
  std::vector<double> action_units() const;
  // - the calibrated mouth opening in [0, 1], and speech (1) versus silence (0);
  std::vector<double> mouth_opening() const;
  std::vector<double> voicing() const;
  // - Rhubarb Lip Sync's mouth shapes, one letter (A-H, X) per frame, and as Rhubarb's timed
  //   cues (its timing rules, all nine shapes).
  std::string mouth_shapes() const;
  struct MouthCue {
    double start = 0;  // seconds
    double end = 0;
    char shape = 'X';
  };
  std::vector<MouthCue> mouth_cues() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }
  explicit Motion(std::unique_ptr<Impl> impl);

 private:
  std::unique_ptr<Impl> impl_;
};

// One frame as a stream delivers it, with its controls (docs/controls.md) as the motion's, from
// what the stream has heard so far. The pointers are valid during the callback only.
struct Frame {
  int index = 0;
  double time = 0;
  int state = 0;
  double confidence = 0;           // P(state | the audio up to the look-ahead)
  const double* points = nullptr;  // P x 2: x0, y0, x1, y1, ...
  int point_count = 0;
  const double* blendshapes = nullptr;  // ARKit's 52 (Motion::blendshape_names() order), [0, 1]
  int blendshape_count = 0;
  const double* visemes = nullptr;      // the 15 visemes (Motion::viseme_names() order)
  int viseme_count = 0;
  double mouth_opening = 0;  // calibrated, [0, 1], times voicing
  double voicing = 0;        // speech 1 .. silence 0
  char mouth_shape = 'X';    // Rhubarb's letter, A-H or X
  double audio_seconds = 0;  // seconds of audio pushed when the frame became final
};
using FrameCallback = std::function<void(const Frame& frame)>;

// How a stream trades look-ahead for accuracy (docs/live.md).
struct StreamOptions {
  // Frames the decoder and eq. 3 look past a frame before it is final, on top of the features'
  // own ~75 ms (analysis window and deltas): 1 frame (40 ms at 25 fps) keeps the whole under
  // 120 ms. A lag past the input's end delivers every frame at Finish(), equal to Animate with
  // running normalisation and without the phonetic stream.
  int lag = 1;
  // Frames made final together: 1 delivers each as soon as it can; larger batches the work.
  int block = 1;
  // true: Finish() returns every frame as a Motion; false: it returns no frames and memory
  // stays flat however long the stream runs (a live feed read through the callback only).
  bool keep_motion = true;
  // The input's name in error messages ("<stdin>", a device).
  std::string name = "<stream>";
};

class Animator;
class Exporter;
struct ExportOutput;

// Audio pushed in pieces, each frame delivered through the callback as soon as it is final
// (StreamOptions::lag). A stream normalises the features by the audio so far (5 s memory) and
// does without the phonetic stream, whose decoder needs the whole utterance; AnimateOptions'
// adapt is refused (adapt the model first: Model::AdaptedTo).
class VOXFACE_API Stream {
 public:
  ~Stream();
  Stream(Stream&& other) noexcept;
  Stream& operator=(Stream&& other) noexcept;
  // `count` floats, interleaved when the stream has several channels, full scale 1.0. Calls the
  // callback for every frame that became final; an exception it throws leaves Push unchanged
  // and ends the stream.
  void Push(const float* samples, std::size_t count);
  // Ends the audio: delivers the remaining frames and returns the motion (see keep_motion).
  Motion Finish();
  // Seconds of audio past a frame's time the stream needs before it delivers the frame: the
  // features' look-ahead, the lag, and the resampler's delay for input not at 16 kHz.
  double lookahead_seconds() const;

 private:
  friend class Animator;
  struct Impl;
  explicit Stream(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Turns audio into motion with one model. Const and thread-safe: one Animator may animate
// several inputs at once.
class VOXFACE_API Animator {
 public:
  // Throws Error for an option out of range or an inconsistent model.
  explicit Animator(const Model& model, const AnimateOptions& options = {});
  ~Animator();
  Animator(Animator&& other) noexcept;
  Animator& operator=(Animator&& other) noexcept;

  // Any file the library decodes: WAV, FLAC, Ogg, MP3, a video's sound track.
  Motion AnimateFile(const std::string& path) const;
  // The same, reporting each stage as it goes (analysis, the phone decode, synthesis, in frames
  // of the motion).
  Motion AnimateFile(const std::string& path, const ProgressCallback& progress) const;
  // Animates the file at `audio_path` and writes every output, each file whole or not at all.
  // The built-in formats whose files grow frame by frame (json, csv, controls-json,
  // controls-csv, visemes-csv and Rhubarb's cue files) are written as the motion is made,
  // block by block, so the motion is never held whole: memory stays flat however long the
  // input (an hour in under 140 MB). With any other output among them (html, glb, gltf, mp4, an
  // application's exporter) the whole Motion is made first and each output written from it
  // (Exporter::Write). The same bytes either way.
  void AnimateFileTo(const std::string& audio_path, const std::vector<ExportOutput>& outputs,
                     const ProgressCallback& progress = {}) const;
  // `count` float samples at `sample_rate` Hz, `channels` interleaved (downmixed and resampled to
  // the model's analysis rate). `name` is used in error messages.
  Motion Animate(const float* samples, std::size_t count, int sample_rate, int channels = 1,
                 const std::string& name = "<samples>") const;
  // A stream of pushed audio (see Stream). Throws UsageError with AnimateOptions::adapt.
  Stream Start(int sample_rate, int channels, FrameCallback on_frame) const;
  Stream Start(int sample_rate, int channels, FrameCallback on_frame, const StreamOptions& options) const;

  const Model& model() const;
  const AnimateOptions& options() const;

 private:
  friend class Stream;
  struct Impl;
  std::shared_ptr<const Impl> impl_;  // shared with the streams it starts
};

// Where a Motion is written. Exporters are found by name ("json") or by a path's extension
// (".json", case-insensitive; the longest one a path ends with wins, so "x.controls.csv" is the
// controls); a format is one Exporter registered once (docs/api.md lists the built-in ones).
struct ExportContext {
  const Model* model = nullptr;  // for formats that need it (the player's, the head's, the MP4's face)
  std::string audio_path;        // the audio the motion came from (muxed into video formats)
  // The MP4 preview's picture: "2d" warps the reference photo, "3d" renders the textured 3D
  // head (docs/head3d.md), turning it by up to `yaw_degrees` (|yaw| <= 60; 0 = frontal) in a
  // slow 8 s sway so the depth shows.
  std::string view = "2d";
  double yaw_degrees = 0;
  // The MP4 preview's size in pixels, both even; 0 x 0: the model's reference frame size.
  int width = 0;
  int height = 0;
  // Rhubarb Lip Sync's cue files (rhubarb-tsv, -xml, -json, -dat; docs/lipsync.md): its
  // --extendedShapes, --datFrameRate (24-100) and --datUsePrestonBlair.
  std::string extended_shapes = "GHX";
  double dat_frame_rate = 24;
  bool dat_use_preston_blair = false;
  // Told how far the writing has got, for formats that take long (the MP4 preview, frame by
  // frame); empty: not told.
  ProgressCallback progress{};
};

// What a format reads besides the motion's points: the registry records it, so callers can
// check before the work that what a format needs is there.
struct ExportNeeds {
  bool model = false;     // ExportContext::model
  bool audio = false;     // ExportContext::audio_path, a file on disk
  bool controls = false;  // the motion's controls (computed when first asked for, then shared)
  bool training = false;  // made by libvoxface_train (link voxface::train)
};

class VOXFACE_API Exporter {
 public:
  virtual ~Exporter();
  virtual std::string name() const = 0;
  // Lower-case, with the dot: {".json"}.
  virtual std::vector<std::string> extensions() const = 0;
  // Writes `motion` to `path` atomically (no half-written file on failure); throws Error.
  virtual void Write(const Motion& motion, const ExportContext& context, const std::string& path) const = 0;
  // What it reads; by default nothing beyond the motion.
  virtual ExportNeeds needs() const;
  // The same bytes to a stream (text formats; `voxface lipsync` without -o writes to stdout). By
  // default throws Error: the format is written to files only.
  virtual void WriteStream(const Motion& motion, const ExportContext& context, std::ostream& out) const;
};

// Adds a format (replacing one of the same name). The library registers json, csv,
// controls-json, controls-csv, rhubarb-tsv, rhubarb-xml, rhubarb-json, rhubarb-dat, html, glb and
// gltf; mp4 is known but written only once the training library is loaded, which registers it.
VOXFACE_API void RegisterExporter(std::shared_ptr<const Exporter> exporter);
// By name, or else by the extension of `name_or_path`; throws Error listing the known formats.
VOXFACE_API std::shared_ptr<const Exporter> FindExporter(const std::string& name_or_path);
VOXFACE_API std::vector<std::string> ExporterNames();
// One output of Animator::AnimateFileTo.
struct ExportOutput {
  std::string path;
  std::shared_ptr<const Exporter> exporter;  // FindExporter(path) when null
  ExportContext context;
};

// FindExporter(format.empty() ? path : format)->Write(motion, context, path).
VOXFACE_API void Export(const Motion& motion, const std::string& path, const ExportContext& context = {},
                        const std::string& format = "");

}  // namespace voxface
