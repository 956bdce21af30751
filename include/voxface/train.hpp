// voxface training and research API (libvoxface_train): track facial points in a video, train a
// model from speech videos (TR-98-20 §2), score it on held-out clips (§3.1), extract audio
// features, and run the figure-eight demonstration (Figure 4). Above the runtime API
// (voxface.hpp); it links OpenCV, dlib and video decoding, which the runtime library does not.
//
//   voxface::TrainOptions options;                    // 24 states, entropic, dlib tracker
//   options.Set("states", "30");
//   voxface::TrainResult r = voxface::Train({{"a.mpg"}, {"b.mpg"}}, options);
//   r.model.Save("speaker.vxf");
//
// Options are described once: Describe() lists every key with its command-line flag, default
// and why the default is what it is (the CLI's flags and docs/options.md come from it, and a
// trained model's provenance records the same keys). Set() takes text as a user types it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "voxface/cluster.hpp"
#include "voxface/export.h"
#include "voxface/voxface.hpp"

namespace voxface {

// One option: its key (as a model's provenance records it), its command-line flag ("" when set
// through the API only), its default as text, why, and the values an enumeration allows.
struct OptionInfo {
  std::string key;
  std::string flag;
  std::string default_value;
  std::string help;
  std::vector<std::string> choices;
  bool is_boolean = false;
  // A boolean whose flag turns it off (`--no-smooth` sets smooth false).
  bool negated_flag = false;
  // Recorded in a trained model (false: how the work runs, e.g. threads and file locations).
  bool recorded = true;
  // The value's type: "boolean", "integer", "number" or "text" (what `--help` shows it as).
  std::string type = "text";
};

// Tracking options (`voxface track`): tracker backend and its settings.
class VOXFACE_API TrackOptions {
 public:
  TrackOptions();
  ~TrackOptions();
  TrackOptions(const TrackOptions& other);
  TrackOptions& operator=(const TrackOptions& other);

  static const std::vector<OptionInfo>& Describe();
  // Throws UsageError naming the key for an unknown key or a value of the wrong type.
  void Set(const std::string& key, const std::string& value);
  std::string Get(const std::string& key) const;
  // Throws UsageError naming the first value out of range; Track() checks the same.
  void Validate() const;
  // The options Set that `tracker` does not read (an option of another tracker), one sentence
  // each naming the flag: they change nothing, and `voxface` refuses them.
  std::vector<std::string> IgnoredOptions() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// Facial points over a video's frames, as the tracker found them.
class VOXFACE_API Tracks {
 public:
  Tracks();
  ~Tracks();
  Tracks(const Tracks& other);
  Tracks(Tracks&& other) noexcept;
  Tracks& operator=(const Tracks& other);
  Tracks& operator=(Tracks&& other) noexcept;

  int frames() const;
  int point_count() const;
  const std::vector<std::string>& point_names() const;
  double fps() const;
  double time(int frame) const;
  // Image pixels of point `point` on frame `frame` (0-based); confidence in [0, 1].
  double x(int frame, int point) const;
  double y(int frame, int point) const;
  double confidence(int frame, int point) const;
  // The same with head motion removed (the registered face the model learns).
  double registered_x(int frame, int point) const;
  double registered_y(int frame, int point) const;
  // The tracker's mesh, as pairs of point indices.
  std::vector<std::pair<int, int>> edges() const;
  // Writes .csv or .json (chosen by the extension; docs/tracking.md has the layout).
  void Save(const std::string& path) const;
  // Throws Error unless Save can write `path`'s format: checked before tracking, so a typo in
  // the output name costs nothing.
  static void CheckOutputPath(const std::string& path);

  struct Impl;
  const Impl& impl() const { return *impl_; }
  explicit Tracks(std::unique_ptr<Impl> impl);

 private:
  std::unique_ptr<Impl> impl_;
};

// Tracks the face in `video` (anything FFmpeg decodes). Throws Error naming the video when it
// is missing or corrupt, holds no face, or the landmark model is not installed.
VOXFACE_API Tracks Track(const std::string& video, const TrackOptions& options = {});
// The same, reporting the frames as they are tracked ("tracking"; a backend that reads the video
// again reports "tracking, pass 2" and so on).
VOXFACE_API Tracks Track(const std::string& video, const TrackOptions& options, const ProgressCallback& progress);
// The video with the tracked points and mesh drawn (confidence as colour), its sound kept (MP4).
VOXFACE_API void WriteTrackOverlay(const std::string& video, const Tracks& tracks, const std::string& path);
VOXFACE_API void WriteTrackOverlay(const std::string& video, const Tracks& tracks, const std::string& path,
                                   const ProgressCallback& progress);
// Throws Error unless `path` is a name WriteTrackOverlay writes (.mp4).
VOXFACE_API void CheckOverlayPath(const std::string& path);

// Training options (`voxface train`): the HMM, the vocal remap, the PCA and the tracker's keys.
class VOXFACE_API TrainOptions {
 public:
  TrainOptions();
  ~TrainOptions();
  TrainOptions(const TrainOptions& other);
  TrainOptions& operator=(const TrainOptions& other);

  static const std::vector<OptionInfo>& Describe();
  void Set(const std::string& key, const std::string& value);
  std::string Get(const std::string& key) const;
  // Throws UsageError naming the first invalid option (e.g. 1 state), so a long run fails at once.
  void Validate() const;
  // As TrackOptions::IgnoredOptions, for the tracking options training runs.
  std::vector<std::string> IgnoredOptions() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// A training or test clip: a speech video and, optionally, a tracks file made earlier (OpenFace
// or points CSV) used instead of tracking the video.
struct ClipInput {
  std::string video;
  std::string tracks = {};  // empty: track the video
  // What the clip says (text), for a model with the phonetic stream: `Evaluate` scores the clip
  // with its words aligned, as `animate --transcript` animates. Empty: unknown.
  std::string transcript = {};
};

struct ClipProgress {
  int index = 0;  // 0-based, of `count`
  int count = 0;
  std::string name;
  int frames = 0;
  double mean_confidence = 0;
};
struct IterationProgress {
  int iteration = 0;
  double z = 0;              // entropic prior weight
  double log_posterior = 0;  // nats
  double log_likelihood = 0;
  int states = 0;
  int transitions = 0;
};
struct TrainProgress {
  std::function<void(const ClipProgress&)> on_clip;
  std::function<void(const IterationProgress&)> on_iteration;
};

struct TrainSummary {
  int clips = 0;
  int frames = 0;
  int components = 0;            // PCA dimension K
  double kept_variance = 0;      // fraction of the face's variance K components keep
  int states = 0;                // after trimming
  int transitions = 0;
  double perplexity = 0;         // branching factor of the state machine
  double entropy_rate_bits = 0;  // H(S|X)/T on the training data
};
struct TrainResult {
  Model model;
  TrainSummary summary;
};

// TR-98-20 §2: tracks (or reads) each clip, fits the face space, trains the facial HMM and
// re-maps it to the voice. Throws Error naming the clip or option at fault.
VOXFACE_API TrainResult Train(const std::vector<ClipInput>& clips, const TrainOptions& options = {},
                              const TrainProgress& progress = {});
// The same as one job of `cluster`'s ranks (voxface/cluster.hpp; docs/scale-out.md): every rank
// calls it with the same clips and options. The ranks track their shares of the clips and share
// every EM iteration; each returns the same model, byte for byte the model one process trains
// (save it on rank 0). Progress is reported on rank 0 only. An error in any clip is thrown on
// every rank alike. With options' "checkpoint" set, the loaded clips and each EM iteration are
// kept there and a rerun goes on from them.
VOXFACE_API TrainResult Train(const std::vector<ClipInput>& clips, const TrainOptions& options,
                              const TrainProgress& progress, const Cluster& cluster);

// `voxface eval`'s options.
struct EvaluateOptions {
  // The conventional-HMM and ridge baselines, retrained from the model's training clips
  // (its provenance lists them); false scores only the model's own rows.
  bool baselines = true;
  // Score the vocal rows as `Animator` with AnimateOptions::soft would synthesise them (its
  // default, so eval scores what animate makes unless told otherwise).
  bool soft = true;
  double velocity_weight = 1.0;
  // Score on the test clips' audio adapted as `animate --adapt` would, warp and fMLLR (every row:
  // it is the front end the rows share); a model from `voxface adapt` applies its own either way.
  bool adapt = false;
  // The phonetic stream's weight in the vocal rows (AnimateOptions::phonetic_weight).
  double phonetic_weight = 1.0;
  // A row `vocal_live_lagL` per lag: the clips' audio streamed live (Stream, StreamOptions::lag).
  std::vector<int> live_lags;
};

class VOXFACE_API Evaluation {
 public:
  Evaluation();
  ~Evaluation();
  Evaluation(Evaluation&& other) noexcept;
  Evaluation& operator=(Evaluation&& other) noexcept;
  // The fixed-width table `voxface eval` prints, and the same numbers as JSON.
  std::string table() const;
  std::string json() const;
  void Save(const std::string& path) const;

  struct Impl;
  explicit Evaluation(std::unique_ptr<Impl> impl);

 private:
  std::unique_ptr<Impl> impl_;
};

// TR-98-20 §3.1's reconstruction table of `model` on held-out clips (docs/train-eval.md).
VOXFACE_API Evaluation Evaluate(const Model& model, const std::vector<ClipInput>& clips,
                                const EvaluateOptions& options = {});
// The same, reporting the clips as they are loaded ("loading test clips", then for the baselines
// "loading training clips"; tracking a clip is most of the time).
VOXFACE_API Evaluation Evaluate(const Model& model, const std::vector<ClipInput>& clips,
                                const EvaluateOptions& options, const ProgressCallback& progress);

// TR-98-20 Figure 4: entropic vs conventional HMM on a noisy figure-eight, and three trajectory
// syntheses. Writes DIR/report.json and DIR/figure8.png; returns the report as JSON text.
struct Figure8Options {
  unsigned long long seed = 1;
  int states = 24;
  double period = 60;  // frames per lap, training and test
};
VOXFACE_API std::string RunFigure8Demo(const Figure8Options& options, const std::string& out_dir);

}  // namespace voxface
