// TR-98-20 §2 training pipeline: clips -> face space -> facial HMM -> vocal HMM -> model.
#include "pipeline/train.h"

#include <fstream>
#include <set>
#include <sstream>

#include "features/feature_config_json.h"
#include "features/voice_pitch.h"
#include "controls/calibration.h"
#include "core/error.h"
#include "pipeline/train_option_fields.h"
#include "video/frame_grab.h"

namespace vox::pipeline {

void TrainModelOptions::Validate() const {
  clips.Validate();
  pca.Validate();
  hmm.Validate();
  remap.Validate();
}

std::vector<Eigen::MatrixXd> FacialObservations(const face::FaceSpace& space,
                                                const std::vector<ClipData>& clips) {
  std::vector<Eigen::MatrixXd> points;
  for (const ClipData& c : clips) points.push_back(c.points);
  return space.Observations(points);
}

hmm::TrainResult TrainFacialHmm(const std::vector<Eigen::MatrixXd>& observations,
                                const hmm::TrainOptions& options,
                                const hmm::ProgressCallback& progress, const Collective& ranks,
                                hmm::EmCheckpoint* checkpoint) {
  long frames = 0;
  for (const Eigen::MatrixXd& o : observations) frames += static_cast<long>(o.rows());
  if (frames < options.states)
    Fail("training data: {} frames in {} clip(s) is fewer than the {} HMM states; give more video "
         "or fewer --states",
         frames, observations.size(), options.states);
  return hmm::TrainHmm(observations, options, progress, ranks, checkpoint);
}

std::vector<Eigen::MatrixXd> ClipFeatures(const std::vector<ClipData>& clips) {
  std::vector<Eigen::MatrixXd> out;
  for (const ClipData& c : clips) out.push_back(c.features);
  return out;
}

std::vector<std::string> ClipNames(const std::vector<ClipData>& clips) {
  std::vector<std::string> out;
  for (const ClipData& c : clips) out.push_back(c.name);
  return out;
}

namespace {

// The frame to take the reference image from: frame 0 unless the tracker could not see the face
// there (a blank or damaged opening), then the first frame it tracked with any confidence.
int ReferenceFrame(const ClipData& clip) {
  for (int t = 0; t < clip.frames(); ++t)
    if (clip.confidence(t) > 0) return t;
  return 0;
}

nlohmann::json DiagnosticsJson(const hmm::HmmDiagnostics& d) {
  return {{"frames", d.frames},
          {"log_likelihood", d.log_likelihood},
          {"log_posterior", d.log_posterior},
          {"entropy_rate_bits", d.entropy_rate_bits},
          {"occupancy_entropy_rate_bits", d.occupancy_entropy_rate_bits},
          {"viterbi_posterior_mass", d.viterbi_posterior_mass},
          {"markov_entropy_rate_bits", d.markov.entropy_rate_bits},
          {"perplexity", d.markov.perplexity},
          {"mean_dwell_frames", d.markov.mean_dwell_frames},
          {"states", d.markov.states},
          {"transitions", d.markov.transitions}};
}

std::string ReadText(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::vector<std::string> DataCredits(const std::vector<ClipData>& clips) {
  std::vector<std::string> credits;
  std::set<std::filesystem::path> seen;
  for (const ClipData& c : clips) {
    const std::filesystem::path dir = std::filesystem::absolute(c.name).parent_path();
    for (const std::filesystem::path& d : {dir, dir.parent_path()}) {
      const std::filesystem::path f = (d / "ATTRIBUTION.md").lexically_normal();
      std::error_code ec;
      if (!std::filesystem::is_regular_file(f, ec) || !seen.insert(f).second) continue;
      credits.push_back(ReadText(f));
    }
  }
  return credits;
}

TrainedModel TrainModel(const std::vector<ClipData>& clips, const TrainModelOptions& options,
                        const hmm::ProgressCallback& progress, const Collective& ranks,
                        hmm::EmCheckpoint* checkpoint) {
  options.Validate();
  if (clips.empty()) Fail("train: no clips");
  TrainedModel out;
  model::VoxfaceModel& m = out.model;
  const ClipData& first = clips.front();
  m.frame_rate = first.frame_rate;
  m.mesh_edges = first.mesh_edges;

  std::vector<Eigen::MatrixXd> points;
  for (const ClipData& c : clips) points.push_back(c.points);
  m.face_space = face::FaceSpace::Fit(points, first.point_names, options.pca);
  const std::vector<Eigen::MatrixXd> observations = m.face_space.Observations(points);
  for (const Eigen::MatrixXd& o : observations) out.frames += static_cast<int>(o.rows());

  hmm::TrainResult trained = TrainFacialHmm(observations, options.hmm, progress, ranks, checkpoint);
  m.facial = std::move(trained.model);
  out.report = std::move(trained.report);
  out.diagnostics = hmm::DiagnoseHmm(m.facial, observations, options.hmm.ZAt(options.hmm.max_iterations),
                                     options.hmm.covariance_prior);

  // The audio side hears each clip and its perturbed copies, all with the clip's face: the vocal
  // HMM's densities then cover the voices and channels the copies stand for.
  const std::vector<ClipData> heard = WithAudioCopies(clips);
  const synth::VocalRemapResult vocal = synth::RemapVocalHmm(
      m.facial, FacialObservations(m.face_space, heard), ClipFeatures(heard), options.remap, ClipNames(heard), ranks);
  m.vocal = vocal.vocal;
  m.remap = synth::RemapModeName(options.remap.mode);
  features::FeaturePipelineOptions used = options.clips.features;
  if (used.normalize && used.normalization.variance && used.normalization.stddev_floor.empty())
    used.normalization.stddev_floor = first.stddev_floor;  // what LoadClips found
  m.feature_config = features::FeatureConfigToJson(used);
  // The training speaker's typical pitch, for VTLN at animate time (runtime/warp.h).
  std::vector<double> f0;
  for (const ClipData& c : clips) f0.insert(f0.end(), c.voiced_f0.begin(), c.voiced_f0.end());
  if (!f0.empty()) m.feature_config["reference_f0_hz"] = features::MedianF0(std::move(f0));
  m.feature_columns = first.feature_columns;

  const int ref = ReferenceFrame(first);
  m.reference_png = video::EncodeFramePng(first.name, ref);
  m.reference_points.resize(first.point_names.size(), 2);
  for (size_t k = 0; k < first.point_names.size(); ++k) {
    m.reference_points(static_cast<Eigen::Index>(k), 0) = first.image_points(ref, static_cast<Eigen::Index>(2 * k));
    m.reference_points(static_cast<Eigen::Index>(k), 1) = first.image_points(ref, static_cast<Eigen::Index>(2 * k + 1));
  }
  m.provenance = TrainingProvenance(clips, options, out);
  m.provenance["reference_frame"] = {{"clip", first.name}, {"frame", ref}};
  // The controls' scales (controls/calibration.h): percentiles of each face measure over every
  // training frame, so a blendshape reads 1 at this speaker's 99th percentile.
  {
    const controls::FaceMeasurer measurer(m.face_space.point_names(), m.face_space.mean_face());
    Eigen::MatrixXd all(out.frames, controls::kMeasureCount);
    Eigen::Index row = 0;
    for (const ClipData& c : clips) {
      all.middleRows(row, c.frames()) = measurer.Compute(c.points);
      row += c.frames();
    }
    m.provenance["controls_calibration"] = controls::Calibrate(all).ToJson();
  }
  m.provenance["vocal_remap"] = {{"occupancy", std::vector<double>(vocal.occupancy.data(),
                                                                    vocal.occupancy.data() + vocal.occupancy.size())},
                                 {"global_states", vocal.global_states}};
  m.Validate();
  return out;
}

nlohmann::json TrainingProvenance(const std::vector<ClipData>& clips, const TrainModelOptions& o,
                                  const TrainedModel& trained) {
  nlohmann::json clip_list = nlohmann::json::array();
  for (const ClipData& c : clips)
    clip_list.push_back({{"video", c.name}, {"tracks", c.tracks_file}, {"frames", c.frames()}});
  nlohmann::json options = nlohmann::json::object();
  for (const TrainOptionField& f : TrainOptionFields())
    if (f.recorded) options[f.key] = f.get(o);
  const hmm::IterationRecord& last = trained.report.history.back();
  nlohmann::json out = {
      {"software", std::string("voxface ") + VOX_VERSION},
      {"clips", clip_list},
      {"frames", trained.frames},
      {"options", options},
      {"training", {{"iterations", trained.report.history.size()},
                    {"converged", trained.report.converged},
                    {"final_log_posterior", last.log_posterior},
                    {"final_states", last.states},
                    {"pca_components", trained.model.face_space.components()},
                    {"pca_kept_fraction", trained.model.face_space.pca().kept_fraction()}}},
      {"diagnostics", DiagnosticsJson(trained.diagnostics)}};
  const std::vector<std::string> credits = DataCredits(clips);
  if (!credits.empty()) out["data_credit"] = credits;
  return out;
}

TrainModelOptions OptionsFromProvenance(const nlohmann::json& p) {
  return WithContext("model provenance", [&] {
    if (!p.is_object() || !p.contains("options") || !p["options"].is_object())
      Fail("no training options recorded");
    const nlohmann::json& j = p["options"];
    TrainModelOptions o;
    for (const TrainOptionField& f : TrainOptionFields()) {
      if (!f.recorded) continue;
      if (!j.contains(f.key) && !f.legacy) Fail("options lack '{}'", f.key);
      try {
        f.set(j.contains(f.key) ? j.at(f.key) : *f.legacy, o);
      } catch (const nlohmann::json::exception& e) {
        Fail("option '{}' has a value of the wrong type ({})", f.key, e.what());
      }
    }
    return o;
  });
}

std::vector<ClipInput> ClipsFromProvenance(const nlohmann::json& p) {
  return WithContext("model provenance", [&] {
    if (!p.is_object() || !p.contains("clips") || !p["clips"].is_array() || p["clips"].empty())
      Fail("no training clips recorded");
    std::vector<ClipInput> out;
    for (const nlohmann::json& c : p["clips"]) {
      if (!c.is_object() || !c.contains("video") || !c["video"].is_string())
        Fail("a clip entry has no video path");
      ClipInput in{c["video"].get<std::string>(), ""};
      if (c.contains("tracks") && c["tracks"].is_string()) in.tracks = c["tracks"].get<std::string>();
      out.push_back(in);
    }
    return out;
  });
}

}  // namespace vox::pipeline
