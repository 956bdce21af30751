// Clip data for training and evaluation: tracks + audio features on one frame grid.
#include "pipeline/clip_data.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "audio/audio_source.h"
#include "audio/memory_source.h"
#include "features/frame_sink.h"
#include "features/voice_pitch.h"
#include "augment/perturbation.h"
#include "features/phonetic_stream.h"
#include "pipeline/clip_audio.h"
#include "pipeline/clip_pack.h"
#include "core/error.h"
#include "track/face_template.h"
#include "track/registration.h"
#include "track/ibug68.h"
#include "track/import/import_backend.h"
#include "track/mesh/mesh_backend.h"
#include "track/tracker.h"
#include "video/video_reader.h"

namespace vox::pipeline {

void ClipDataOptions::Validate() const {
  track.Validate();
  features.Validate();
  if (features.analysis_rate) FailOption("clip data: features must be at the video frame rate");
  if (max_frame_mismatch < 0) FailOption("clip data: max_frame_mismatch must be >= 0");
  AsOptionError("augment recipe", [&] { augment::ParseRecipe(augment); });
}

features::FeaturePipelineOptions DefaultVocalFeatures() {
  features::FeaturePipelineOptions o;
  o.deltas = true;
  // Per-utterance mean and variance normalisation (issue 22). The mean: the level and a
  // microphone's or room's fixed colouring drop out. The variance, with the training clips'
  // perturbed copies (DefaultAugmentation): a telephone band or noise that flattens the cepstra
  // reads like the training speech again. On the 80/20 GRID split the training speaker keeps
  // mouth_r 0.833 (0.838 with absolute features) and the telephone band goes 0.645 -> 0.798
  // (docs/train-eval.md "Other voices and microphones"). The s.d. is floored (LoadClips,
  // kStddevFloorFraction), so a steady sound is not blown up.
  o.normalize = true;
  o.normalization.variance = true;
  // Noise suppression of the PLP bands and the energy (issue 22): in noise the silences' energy
  // reads as speech. On the 80/20 split, over three seeds, mouth_r clean 0.830 -> 0.844, the
  // telephone band 0.806 -> 0.821, 10 dB pink noise 0.734 -> 0.744, pitch -4 st 0.810 -> 0.801
  // (docs/train-eval.md "Noise suppression").
  o.features.noise.enabled = true;
  return o;
}

std::string DefaultAugmentation() { return "speed=0.9,speed=1.1,noise=15,rate=8000"; }

Eigen::MatrixXd RegisteredPoints(const track::Tracks& tr) {
  Eigen::MatrixXd out(tr.frames(), 2 * tr.points());
  for (int k = 0; k < tr.points(); ++k) {
    out.col(2 * k) = tr.rx.col(k);
    out.col(2 * k + 1) = tr.ry.col(k);
  }
  return out;
}

Eigen::MatrixXd ImagePoints(const track::Tracks& tr) {
  Eigen::MatrixXd out(tr.frames(), 2 * tr.points());
  for (int k = 0; k < tr.points(); ++k) {
    out.col(2 * k) = tr.x.col(k);
    out.col(2 * k + 1) = tr.y.col(k);
  }
  return out;
}

namespace {

// The template's springs when an imported file names exactly the template's points (a voxface
// tracks.csv read back); imports of other point sets have no mesh.
std::vector<MeshEdge> EdgesFor(const track::Tracks& tr) {
  if (!tr.edges.empty()) return tr.edges;
  const track::FaceTemplate& face = track::DefaultFaceTemplate();
  if (tr.points() != face.size()) return {};
  for (int k = 0; k < face.size(); ++k)
    if (tr.names[k] != face.points[k].name) return {};
  return face.edges;
}

}  // namespace

long CountClipFrames(const std::vector<ClipInput>& inputs) {
  long frames = 0;
  for (const ClipInput& input : inputs) {
    const video::VideoInfo info = video::OpenVideo(input.video)->info();
    if (info.frame_count > 0)
      frames += static_cast<long>(info.frame_count);
    else if (info.fps.num > 0 && info.fps.den > 0)
      frames += std::lround(info.duration_s * info.fps.value());
  }
  return frames;
}

ClipData LoadClip(const ClipInput& input, const ClipDataOptions& options) {
  options.Validate();
  const std::unique_ptr<track::Tracker> tracker = input.tracks.empty() ? track::MakeTracker(options.track) : nullptr;
  return LoadClip(input, options, tracker.get());
}

namespace {

ClipData LoadOne(const ClipInput& input, const ClipDataOptions& options, const track::Tracker* tracker) {
  options.Validate();
  if (input.tracks.empty() && !tracker) Fail("clip {}: no tracker and no tracks file", input.video);
  return WithContext("clip " + input.video, [&] {
    ClipData clip;
    clip.name = input.video;
    clip.tracks_file = input.tracks;
    const video::VideoInfo info = video::OpenVideo(input.video)->info();
    if (!info.has_audio) Fail("no audio track (training and evaluation need the speech)");
    if (info.fps.num <= 0 || info.fps.den <= 0) Fail("unknown frame rate");
    clip.frame_rate = info.fps;

    // A tracks file goes through the import backend, so every clip comes from a Tracker.
    std::unique_ptr<track::Tracker> importer;
    if (!input.tracks.empty()) {
      track::TrackVideoOptions io = options.track;
      io.tracker = "import";
      io.Get<track::ImportBackendOptions>().file = input.tracks;
      importer = track::MakeTracker(io);
    }
    track::Tracks tracks = (importer ? *importer : *tracker).Track(input.video);
    if (tracks.frames() < 1) Fail("no tracked frames");
    clip.point_names = tracks.names;
    clip.mesh_edges = EdgesFor(tracks);
    clip.points = RegisteredPoints(tracks);
    clip.image_points = ImagePoints(tracks);
    clip.confidence = tracks.conf.rowwise().mean();
    if (!clip.points.allFinite()) Fail("tracked points are not finite");

    features::FeaturePipelineOptions fo = options.features;
    if (FloorsPending(fo)) fo.normalization.variance = false;  // divided by ScaleClips
    fo.fps = info.fps;
    fo.num_video_frames = 0;  // the audio's own count, so a mismatch can be seen
    // Decoded once: the features, the perturbed copies and the pitch all read these samples.
    std::unique_ptr<audio::AudioSource> decoded = audio::OpenAudio(input.video, {});
    const int rate = decoded->sample_rate();
    const std::vector<float> samples = audio::ReadAllSamples(*decoded);
    auto sound = [&] { return audio::OpenSamples(samples.data(), samples.size(), rate, 1, input.video, {}); };
    features::FeatureTable table;
    features::ExtractFeatures(*sound(), fo, &table);
    features::AppendPhonetic(samples, rate, fo, input.video, &table, input.transcript);
    clip.feature_columns = table.columns;
    clip.audio_frames = static_cast<int>(table.values.rows());
    const int t = tracks.frames();
    if (clip.audio_frames < 1) Fail("no audio frames");
    if (std::abs(clip.audio_frames - t) > options.max_frame_mismatch)
      Fail("{}: {} frames, but the audio gives {} at {} fps (more than {} apart)",
           input.tracks.empty() ? "the video's tracks" : input.tracks, t, clip.audio_frames, fo.fps.ToString(),
           options.max_frame_mismatch);
    clip.features = features::FitRows(table.values, t);
    AddAudioCopies(samples, rate, input.video, options, fo, &clip);
    clip.voiced_f0 = features::VoicedF0(*sound());
    return clip;
  });
}

}  // namespace

ClipData LoadClip(const ClipInput& input, const ClipDataOptions& options, const track::Tracker* tracker) {
  std::vector<ClipData> one{LoadOne(input, options, tracker)};
  if (FloorsPending(options.features)) ScaleClips(&one);
  return std::move(one.front());
}


Eigen::RowVectorXd MeanFace(const ClipData& clip) { return clip.points.colwise().mean(); }

namespace {

std::vector<int> StablePoints(const std::vector<std::string>& names) {
  if (track::ibug68::IsIbug68(names)) return track::ibug68::StableIndices();
  std::vector<int> out;
  for (const track::TemplatePoint& p : track::DefaultFaceTemplate().points)
    if (p.stable)
      for (size_t k = 0; k < names.size(); ++k)
        if (names[k] == p.name) out.push_back(static_cast<int>(k));
  if (out.size() >= 2) return out;
  out.clear();
  for (size_t k = 0; k < names.size(); ++k) out.push_back(static_cast<int>(k));
  return out;
}

}  // namespace

void AlignToFace(const Eigen::RowVectorXd& reference, ClipData* clip) {
  VOX_ASSERT(reference.size() == clip->points.cols());
  const Eigen::RowVectorXd mean = MeanFace(*clip);
  std::vector<cv::Point2d> from, to;
  for (int k : StablePoints(clip->point_names)) {
    from.emplace_back(mean(2 * k), mean(2 * k + 1));
    to.emplace_back(reference(2 * k), reference(2 * k + 1));
  }
  const track::Similarity s = track::FitSimilarity(from, to, std::vector<double>(from.size(), 1.0), {});
  for (Eigen::Index t = 0; t < clip->points.rows(); ++t)
    for (Eigen::Index k = 0; 2 * k < clip->points.cols(); ++k) {
      const cv::Point2d p = s.Apply({clip->points(t, 2 * k), clip->points(t, 2 * k + 1)});
      clip->points(t, 2 * k) = p.x;
      clip->points(t, 2 * k + 1) = p.y;
    }
}

void RecentreOnFace(const Eigen::RowVectorXd& reference, ClipData* clip) {
  VOX_ASSERT(reference.size() == clip->points.cols());
  const Eigen::RowVectorXd shift = reference - MeanFace(*clip);
  clip->points.rowwise() += shift;
}

std::vector<ClipData> LoadClips(const std::vector<ClipInput>& inputs, const ClipDataOptions& options,
                                const ClipProgress& progress, const Collective& ranks) {
  if (inputs.empty()) Fail("no clips given");
  options.Validate();
  // Each rank tracks its share of the clips (most of a training job's time), weighted by file
  // size so ranks finish together when clips differ in length; every rank then holds them all.
  std::vector<double> weights;
  for (const ClipInput& in : inputs) {
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(in.video, ec);
    weights.push_back(ec ? 1.0 : static_cast<double>(bytes));
  }
  // One tracker per rank for its clips: the landmark backends load their model (~1 s) once.
  std::unique_ptr<track::Tracker> tracker;
  std::vector<ClipData> mine(inputs.size());
  std::vector<bool> loaded_here(inputs.size(), false);  // these are in `mine`: no unpacking
  int done = 0;
  const std::vector<std::string> packed = GatherItems(
      ranks, inputs.size(),
      [&](size_t i) {
        if (inputs[i].tracks.empty() && !tracker) tracker = track::MakeTracker(options.track);
        mine[i] = LoadOne(inputs[i], options, tracker.get());
        loaded_here[i] = true;
        return ranks.size() == 1 ? std::string() : PackClip(mine[i]);
      },
      weights,
      [&](size_t i) {
        // Rank 0 reports every rank's clips as they finish; the others tell it theirs.
        if (!ranks.root()) return ranks.Tell(1);
        done += 1 + ranks.Drain();
        if (progress) progress(static_cast<size_t>(done - 1), inputs.size(), mine[i]);
      });
  std::vector<ClipData> clips;
  clips.reserve(inputs.size());
  // Rank 0's count may lag the others' last notes: the last line says all are in.
  const bool report_all = ranks.root() && progress && done < static_cast<int>(inputs.size());
  for (size_t i = 0; i < inputs.size(); ++i) {
    clips.push_back(loaded_here[i] ? std::move(mine[i]) : UnpackClip(packed[i], "clip " + inputs[i].video));
    const ClipData& c = clips.back();
    const ClipData& first = clips.front();
    if (c.point_names != first.point_names)
      Fail("clip {}: its points differ from those of {} ({} vs {} points)", c.name, first.name,
           c.point_names.size(), first.point_names.size());
    if (c.frame_rate.num * first.frame_rate.den != first.frame_rate.num * c.frame_rate.den)
      Fail("clip {}: frame rate {}/{} differs from {}'s {}/{}", c.name, c.frame_rate.num, c.frame_rate.den, first.name,
           first.frame_rate.num, first.frame_rate.den);
    if (c.feature_columns != first.feature_columns)
      Fail("clip {}: audio feature columns differ from {}'s", c.name, first.name);
  }
  if (report_all) progress(inputs.size() - 1, inputs.size(), clips.back());
  if (FloorsPending(options.features)) ScaleClips(&clips);
  const Eigen::RowVectorXd reference = MeanFace(clips.front());
  for (size_t i = 1; i < clips.size(); ++i) {
    AlignToFace(reference, &clips[i]);
    RecentreOnFace(reference, &clips[i]);
  }
  return clips;
}

}  // namespace vox::pipeline
