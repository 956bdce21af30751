// Training-side pipeline: clip data (tracks + features on one frame grid), tracks-file import
// dispatch, the feature configuration's JSON, provenance round trips, and bad input that must
// be a clear error naming the clip (no audio, no face, fewer frames than states).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "features/feature_config_json.h"
#include "common/shell_util.h"
#include "core/error.h"
#include "model/voxface_model.h"
#include "pipeline/train.h"
#include "pipeline/train_option_fields.h"
#include "track/dlib/dlib_backend.h"
#include "track/face_template.h"
#include "track/hybrid/hybrid_backend.h"
#include "track/mesh/mesh_backend.h"

namespace vox::pipeline {
namespace {

namespace fs = std::filesystem;

fs::path TrainDir() { return testutil::ScratchDir("vox_pipeline_train_test"); }

using testutil::Shell;

using testutil::HaveFfmpeg;

// A 2 s synthetic test pattern: no audio track, and no face either.
fs::path SilentTestPattern() {
  const fs::path p = TrainDir() / "testsrc_no_audio.mp4";
  if (!fs::exists(p))
    Shell("ffmpeg -y -loglevel error -f lavfi -i testsrc=duration=2:size=320x240:rate=25 -pix_fmt yuv420p " +
          p.string());
  return p;
}

// The same pattern with a tone: audio is fine, there is no face to track.
fs::path ToneTestPattern() {
  const fs::path p = TrainDir() / "testsrc_tone.mp4";
  if (!fs::exists(p))
    // 10 frames: the face detector looks at every one before it gives up (1.5 s a frame under ASan).
    Shell("ffmpeg -y -loglevel error -f lavfi -i testsrc=duration=0.4:size=320x240:rate=25 -f lavfi -i "
          "sine=frequency=220:duration=0.4 -pix_fmt yuv420p -c:a aac -shortest " + p.string());
  return p;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return DescribeException(e);
  }
  return "";
}

TEST(ClipData, VideoWithoutAudioIsAnErrorNamingTheClip) {
  if (!HaveFfmpeg()) GTEST_SKIP() << "ffmpeg CLI not installed";
  const fs::path video = SilentTestPattern();
  ASSERT_TRUE(fs::exists(video));
  const ClipDataOptions options;
  const std::string msg = ErrorOf([&] { LoadClip({video.string(), ""}, options); });
  EXPECT_NE(msg.find(video.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("no audio"), std::string::npos) << msg;
}

TEST(ClipData, VideoWithoutAFaceIsAnErrorNamingTheClip) {
  if (!HaveFfmpeg()) GTEST_SKIP() << "ffmpeg CLI not installed";
  const fs::path video = ToneTestPattern();
  ASSERT_TRUE(fs::exists(video));
  const ClipDataOptions options;
  const std::string msg = ErrorOf([&] { LoadClip({video.string(), ""}, options); });
  EXPECT_NE(msg.find("clip " + video.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("face"), std::string::npos) << msg;
}

TEST(TrainCli, ClipWithoutAudioFailsWithOneLineNamingIt) {
  if (!HaveFfmpeg()) GTEST_SKIP() << "ffmpeg CLI not installed";
  const fs::path video = SilentTestPattern();
  const fs::path model = TrainDir() / "never.vxf";
  const auto [rc, out] = Shell(std::string(VOX_CLI_PATH) + " train " + video.string() + " -o " + model.string());
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("voxface: error: clip " + video.string()), std::string::npos) << out;
  EXPECT_NE(out.find("no audio"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(model));
}

TEST(TrainCli, TracksCountMustMatchVideos) {
  const auto [rc, out] = Shell(std::string(VOX_CLI_PATH) + " train a.mpg b.mpg --tracks a.csv -o " +
                               (TrainDir() / "x.vxf").string());
  EXPECT_EQ(rc, 2) << out;  // a mistake on the command line, found before any clip is read
  EXPECT_NE(out.find("usage error: --tracks: 1 files for 2 videos"), std::string::npos) << out;
}

// Synthetic clips without video: enough for the stages before the reference frame is read.
ClipData SyntheticClip(int frames, unsigned seed) {
  const track::FaceTemplate& face = track::DefaultFaceTemplate();
  ClipData c;
  c.name = "synthetic" + std::to_string(seed);
  for (const auto& p : face.points) c.point_names.push_back(p.name);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, 1);
  c.points.resize(frames, 2 * face.size());
  for (int t = 0; t < frames; ++t)
    for (int k = 0; k < face.size(); ++k) {
      c.points(t, 2 * k) = 100 + 120 * face.points[k].u + n(rng);
      c.points(t, 2 * k + 1) = 80 + 140 * face.points[k].v + n(rng);
    }
  c.image_points = c.points;
  c.confidence = Eigen::VectorXd::Ones(frames);
  c.features = Eigen::MatrixXd::NullaryExpr(frames, 4, [&](Eigen::Index, Eigen::Index) { return n(rng); });
  c.feature_columns = {"a", "b", "c", "d"};
  return c;
}

TEST(Train, FewerFramesThanStatesIsAClearError) {
  TrainModelOptions o;
  o.hmm.states = 24;
  const std::vector<ClipData> clips = {SyntheticClip(10, 1), SyntheticClip(8, 2)};
  const std::string msg = ErrorOf([&] { TrainModel(clips, o); });
  EXPECT_NE(msg.find("18 frames in 2 clip(s) is fewer than the 24 HMM states"), std::string::npos) << msg;
}

TEST(Train, FacialObservationsArePositionsAndVelocitiesPerClip) {
  const std::vector<ClipData> clips = {SyntheticClip(30, 3), SyntheticClip(20, 4)};
  std::vector<Eigen::MatrixXd> points = {clips[0].points, clips[1].points};
  const face::FaceSpace space = face::FaceSpace::Fit(points, clips[0].point_names, {});
  const std::vector<Eigen::MatrixXd> obs = FacialObservations(space, clips);
  ASSERT_EQ(obs.size(), 2u);
  const int k = space.components();
  EXPECT_EQ(obs[0].rows(), 30);
  EXPECT_EQ(obs[1].rows(), 20);
  EXPECT_EQ(obs[1].cols(), 2 * k);
  // Velocity of frame 0 of the second clip is 0, not the jump from the first clip's end.
  EXPECT_EQ(obs[1].row(0).tail(k).norm(), 0.0);
  EXPECT_NEAR((obs[1].row(5).head(k) - obs[1].row(4).head(k) - obs[1].row(5).tail(k)).norm(), 0, 1e-9);
}

TEST(ClipData, RegisteredPointsInterleaveXAndY) {
  track::Tracks tr;
  tr.names = {"a", "b"};
  tr.Resize(3, 2);
  for (int t = 0; t < 3; ++t)
    for (int k = 0; k < 2; ++k) tr.rx(t, k) = 10 * t + k, tr.ry(t, k) = 100 + 10 * t + k;
  const Eigen::MatrixXd p = RegisteredPoints(tr);
  ASSERT_EQ(p.rows(), 3);
  ASSERT_EQ(p.cols(), 4);
  EXPECT_EQ(p(2, 0), 20);
  EXPECT_EQ(p(2, 1), 120);
  EXPECT_EQ(p(2, 2), 21);
  EXPECT_EQ(p(2, 3), 121);
}

TEST(ClipData, RecentreOnFaceMovesTheMeanAndKeepsTheMotion) {
  ClipData c;
  c.points.resize(4, 4);
  c.points << 0, 0, 10, 0,  //
      1, 0, 11, 2,          //
      2, 0, 12, 0,          //
      1, 0, 11, -2;
  const Eigen::MatrixXd before = c.points;
  Eigen::RowVectorXd reference(4);
  reference << 5, 5, 20, 5;
  RecentreOnFace(reference, &c);
  EXPECT_NEAR((MeanFace(c) - reference).norm(), 0, 1e-12);
  // Frame-to-frame motion (what the HMM's velocities see) is untouched.
  for (Eigen::Index t = 1; t < 4; ++t)
    EXPECT_NEAR(((c.points.row(t) - c.points.row(t - 1)) - (before.row(t) - before.row(t - 1))).norm(), 0,
                1e-12);
}

TEST(FeatureConfig, RoundTripsThroughJson) {
  features::FeaturePipelineOptions o = DefaultVocalFeatures();
  o.features.groups = features::ParseFeatureGroups("rasta-plp,energy,pitch");
  o.features.lpc.order = 10;
  o.normalize = true;
  o.normalization.variance = false;
  const features::FeaturePipelineOptions back = features::FeatureConfigFromJson(features::FeatureConfigToJson(o));
  EXPECT_EQ(back.features.groups, o.features.groups);
  EXPECT_EQ(back.features.lpc.order, 10);
  EXPECT_TRUE(back.deltas);
  EXPECT_TRUE(back.normalize);
  EXPECT_TRUE(back.normalization.mean);
  EXPECT_FALSE(back.normalization.variance);
  EXPECT_TRUE(back.normalization.stddev_floor.empty());
  EXPECT_FALSE(back.phonetic);
  EXPECT_FALSE(features::FeatureConfigToJson(o).contains("phonetic"));  // models without it keep their bytes
  o.phonetic = true;
  EXPECT_TRUE(features::FeatureConfigFromJson(features::FeatureConfigToJson(o)).phonetic);
  o.phonetic = false;
  o.normalization.variance = true;
  o.normalization.stddev_floor = {0.5, 0.25, 2.0};
  const features::FeaturePipelineOptions floored =
      features::FeatureConfigFromJson(features::FeatureConfigToJson(o));
  EXPECT_TRUE(floored.normalization.variance);
  EXPECT_EQ(floored.normalization.stddev_floor, o.normalization.stddev_floor);
}

// The floors: a column flatter than its floor is divided by the floor, not by its own s.d.; one
// above it by its own, as plain variance normalisation does.
TEST(FeatureConfig, VarianceFloorsBoundTheScaling) {
  Eigen::MatrixXd x(4, 2);
  x << 0.01, 2, -0.01, -2, 0.01, 2, -0.01, -2;  // s.d. 0.01 and 2
  features::NormalizationOptions o;
  o.stddev_floor = {1.0, 1.0};
  features::NormalizeColumns(o, &x);
  EXPECT_NEAR(x(0, 0), 0.01, 1e-12);
  EXPECT_NEAR(x(0, 1), 1.0, 1e-12);
  o.stddev_floor = {1.0};
  EXPECT_NE(ErrorOf([&] { features::NormalizeColumns(o, &x); }).find("1 s.d. floors for 2 columns"),
            std::string::npos);
}

TEST(FeatureConfig, BadFieldsAreErrorsNamingThem) {
  nlohmann::json j = features::FeatureConfigToJson(DefaultVocalFeatures());
  j["groups"] = {"rasta-plp", "no-such-group"};
  EXPECT_NE(ErrorOf([&] { features::FeatureConfigFromJson(j); }).find("no-such-group"), std::string::npos);
  j = features::FeatureConfigToJson(DefaultVocalFeatures());
  j.erase("deltas");
  EXPECT_NE(ErrorOf([&] { features::FeatureConfigFromJson(j); }).find("'deltas'"), std::string::npos);
  j = features::FeatureConfigToJson(DefaultVocalFeatures());
  j["lpc_order"] = "twelve";
  EXPECT_NE(ErrorOf([&] { features::FeatureConfigFromJson(j); }).find("lpc_order"), std::string::npos);
  j = features::FeatureConfigToJson(DefaultVocalFeatures());
  j["normalize_stddev_floor"] = {1.0, -2.0};
  EXPECT_NE(ErrorOf([&] { features::FeatureConfigFromJson(j); }).find("normalize_stddev_floor"), std::string::npos);
}

TEST(Provenance, OptionsAndClipsRoundTrip) {
  TrainModelOptions o;
  o.hmm.states = 7;
  o.hmm.seed = 99;
  o.hmm.z.anneal_iterations = 3;
  o.remap.mode = synth::RemapMode::kSoft;
  o.pca.variance_fraction = 0.9;
  o.clips.track.tracker = "hybrid";
  o.clips.track.Get<track::DlibOptions>().smooth = false;
  o.clips.track.Get<track::DlibOptions>().landmarks.subpixel = 8;
  o.clips.track.Get<track::HybridOptions>().prior_sd_iod = 0.02;
  o.clips.track.Get<track::MeshOptions>().track.lip_channel = track::LipChannel::kRedGreen;
  TrainedModel t;
  t.report.history.push_back({});
  std::vector<ClipData> clips = {SyntheticClip(5, 1), SyntheticClip(6, 2)};
  clips[1].tracks_file = "two.csv";
  t.model.face_space = face::FaceSpace::Fit({clips[0].points, clips[1].points}, clips[0].point_names, {});
  const nlohmann::json p = TrainingProvenance(clips, o, t);
  const TrainModelOptions back = OptionsFromProvenance(p);
  EXPECT_EQ(back.hmm.states, 7);
  EXPECT_EQ(back.hmm.seed, 99u);
  EXPECT_EQ(back.hmm.z.anneal_iterations, 3);
  EXPECT_EQ(back.remap.mode, synth::RemapMode::kSoft);
  EXPECT_DOUBLE_EQ(back.pca.variance_fraction, 0.9);
  EXPECT_EQ(back.clips.track.tracker, "hybrid");
  EXPECT_FALSE(back.clips.track.Get<track::DlibOptions>().smooth);
  EXPECT_EQ(back.clips.track.Get<track::DlibOptions>().landmarks.subpixel, 8);
  EXPECT_DOUBLE_EQ(back.clips.track.Get<track::HybridOptions>().prior_sd_iod, 0.02);
  EXPECT_EQ(back.clips.track.Get<track::MeshOptions>().track.lip_channel, track::LipChannel::kRedGreen);
  // A model from before the tracker choice was tracked by the mesh.
  nlohmann::json old = p;
  old["options"].erase("tracker");
  EXPECT_EQ(OptionsFromProvenance(old).clips.track.tracker, "mesh");
  old["options"].erase("track_lip_channel");
  EXPECT_EQ(OptionsFromProvenance(old).clips.track.Get<track::MeshOptions>().track.lip_channel,
            track::LipChannel::kGray);
  const std::vector<ClipInput> inputs = ClipsFromProvenance(p);
  ASSERT_EQ(inputs.size(), 2u);
  EXPECT_EQ(inputs[0].video, "synthetic1");
  EXPECT_EQ(inputs[1].tracks, "two.csv");
  EXPECT_EQ(p["clips"][1]["frames"], 6);
  EXPECT_THROW(OptionsFromProvenance(nlohmann::json::object()), Error);
  EXPECT_THROW(ClipsFromProvenance(nlohmann::json::object()), Error);
}

// Every option the provenance records, set away from its default by hand: each entry of the
// field table must see the change (a table entry pointing at the wrong member, or a field this
// list forgets, fails here) and get it back from the provenance.
// The shipped model's provenance reads back through the option tables (the tracking ones joined
// from each backend's, track/track_option_fields.cpp) and gives every option it records again:
// a reordered, renamed or dropped tracking key would fail here.
TEST(Provenance, DefaultModelOptionsRoundTrip) {
  const nlohmann::json p = model::LoadModel(fs::path(VOX_SOURCE_DIR) / "models/default.vxf").provenance;
  ASSERT_TRUE(p.contains("options"));
  const TrainModelOptions back = OptionsFromProvenance(p);
  size_t checked = 0;
  for (const TrainOptionField& f : TrainOptionFields()) {
    if (!f.recorded || !p["options"].contains(f.key)) continue;
    EXPECT_EQ(f.get(back), p["options"][f.key]) << f.key;
    ++checked;
  }
  EXPECT_EQ(checked, p["options"].size()) << "a recorded key no table field reads";
  EXPECT_EQ(p["options"]["tracker"], "dlib");
}

TEST(Provenance, EveryRecordedOptionRoundTrips) {
  TrainModelOptions o;
  o.hmm.states = 7;
  o.hmm.estimator = hmm::Estimator::kMaximumLikelihood;
  o.hmm.seed = 99;
  o.hmm.max_iterations = 41;
  o.hmm.tolerance = 3e-5;
  o.hmm.z.z_start = -0.5;
  o.hmm.z.z_final = 0.75;
  o.hmm.z.anneal_iterations = 3;
  o.hmm.trimming = false;
  o.hmm.trim_interval = 9;
  o.hmm.covariance_prior = !o.hmm.covariance_prior;
  o.hmm.variance_floor = 2e-3;
  o.remap.mode = synth::RemapMode::kSoft;
  o.remap.variance_floor = 0.02;
  o.pca.variance_fraction = 0.9;
  o.pca.max_components = 5;
  o.clips.track.tracker = "hybrid";
  o.clips.track.Get<track::MeshOptions>().track.passes = 2;
  o.clips.track.Get<track::MeshOptions>().track.lip_channel = track::LipChannel::kRedGreen;
  o.clips.track.Get<track::DlibOptions>().smooth = false;
  o.clips.track.Get<track::DlibOptions>().landmarks.subpixel = 8;
  o.clips.track.Get<track::HybridOptions>().prior_sd_iod = 0.02;
  o.clips.max_frame_mismatch = 4;
  o.clips.features.normalize = false;
  o.clips.augment = "noise=20+band=300-3400";
  o.clips.features.normalization.variance = false;
  o.clips.features.phonetic = true;
  o.clips.features.features.noise.enabled = false;
  TrainedModel t;
  t.report.history.push_back({});
  const std::vector<ClipData> clips = {SyntheticClip(5, 1)};
  t.model.face_space = face::FaceSpace::Fit({clips[0].points}, clips[0].point_names, {});
  const nlohmann::json p = TrainingProvenance(clips, o, t);
  const TrainModelOptions back = OptionsFromProvenance(p);
  const TrainModelOptions defaults;
  size_t recorded = 0;
  for (const TrainOptionField& f : TrainOptionFields()) {
    if (!f.recorded) {
      EXPECT_FALSE(p["options"].contains(f.key)) << f.key << ": how the work runs, not recorded";
      continue;
    }
    ++recorded;
    EXPECT_NE(f.get(o), f.get(defaults)) << f.key << ": not set away from its default above";
    EXPECT_EQ(f.get(back), f.get(o)) << f.key;
    EXPECT_EQ(p["options"][f.key], f.get(o)) << f.key;
  }
  EXPECT_EQ(p["options"].size(), recorded);
  nlohmann::json bad = p;
  bad["options"]["states"] = "seven";
  EXPECT_NE(ErrorOf([&] { OptionsFromProvenance(bad); }).find("'states'"), std::string::npos);
}

}  // namespace
}  // namespace vox::pipeline
