// End to end on the shared GRID clips (CI-sized: 4 training clips, few states): train a model,
// save and reload it, evaluate one held-out clip with every row of TR-98-20 §3.1 plus the
// baselines, through the library and through `voxface train` / `voxface eval`. Also the report's
// JSON layout and the metric point choice, which need no data.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "augment/perturbation.h"
#include "common/shell_util.h"
#include "core/error.h"
#include "model/voxface_model.h"
#include "pipeline/evaluate.h"
#include "runtime/animate.h"
#include "pipeline/train.h"
#include "track/ibug68.h"
#include "track/mesh/mesh_backend.h"

namespace vox::pipeline {
namespace {

namespace fs = std::filesystem;

fs::path EvalDir() { return testutil::ScratchDir("vox_pipeline_evaluate_test"); }

using testutil::Shell;

std::string Grid(const std::string& stem) {
  const fs::path p = fs::path(VOX_SHARED_DIR) / "data/grid-s1/video" / (stem + ".mpg");
  return fs::exists(p) ? p.string() : "";
}

const std::vector<std::string> kTrain = {"bbaf2n", "bbas3a", "bbbm1s", "bbie8n"};
const std::string kTest = "bbir8p";

// Small but real: few states and iterations keep the suite well under a minute on 2 cores.
TrainModelOptions SmallOptions() {
  TrainModelOptions o;
  o.hmm.states = 6;
  o.hmm.max_iterations = 12;
  o.hmm.z.anneal_iterations = 4;
  o.hmm.trim_interval = 3;
  o.clips.track.Get<track::MeshOptions>().track.passes = 2;
  return o;
}

// The clips are tracked once for the whole suite.
struct SharedClips {
  std::vector<ClipData> train, test;
};
const SharedClips* Clips() {
  static const SharedClips* clips = [] () -> const SharedClips* {
    if (Grid(kTest).empty()) return nullptr;
    auto* c = new SharedClips;
    std::vector<ClipInput> in;
    for (const std::string& s : kTrain) in.push_back({Grid(s), ""});
    c->train = LoadClips(in, SmallOptions().clips);
    c->test = LoadClips({{Grid(kTest), ""}}, SmallOptions().clips);
    return c;
  }();
  return clips;
}

bool Finite(const eval::TrajectoryMetrics& m) {
  return std::isfinite(m.err) && std::isfinite(m.rmse_px) && std::isfinite(m.rmse_iod) &&
         std::isfinite(m.vel_rmse_px) && std::isfinite(m.mouth_r);
}

TEST(PipelineShared, ClipsHaveTracksAndFeaturesOnOneFrameGrid) {
  const SharedClips* c = Clips();
  if (!c) GTEST_SKIP() << "../shared not present";
  for (const ClipData& clip : c->train) {
    EXPECT_EQ(clip.frames(), 75) << clip.name;  // GRID: 3.00 s at 25 fps
    EXPECT_EQ(clip.features.rows(), 75) << clip.name;
    EXPECT_EQ(clip.points.cols(), 2 * static_cast<int>(clip.point_names.size()));
    EXPECT_EQ(clip.feature_columns.size(), static_cast<size_t>(clip.features.cols()));
    EXPECT_EQ(clip.frame_rate.num, 25);
    EXPECT_FALSE(clip.mesh_edges.empty());
    EXPECT_TRUE(clip.features.allFinite());
    EXPECT_LE(std::abs(clip.audio_frames - clip.frames()), 1);
  }
  // Deltas double the default 22 columns (DefaultVocalFeatures).
  EXPECT_EQ(c->train[0].features.cols(), 44);
  // Every clip sits on the first clip's mean face (AlignToFace, then RecentreOnFace), and keeps
  // its own motion: the lips still move within each clip.
  const Eigen::RowVectorXd reference = MeanFace(c->train[0]);
  for (const ClipData& clip : c->train) {
    EXPECT_LT((MeanFace(clip) - reference).cwiseAbs().maxCoeff(), 1e-9) << clip.name;
    EXPECT_GT((clip.points.rowwise() - reference).cwiseAbs().maxCoeff(), 0.5) << clip.name;
  }
}

TEST(PipelineShared, TrainSaveLoadEvaluate) {
  const SharedClips* c = Clips();
  if (!c) GTEST_SKIP() << "../shared not present";
  const TrainModelOptions o = SmallOptions();
  const TrainedModel trained = TrainModel(c->train, o);
  const model::VoxfaceModel& m = trained.model;
  EXPECT_EQ(trained.frames, 4 * 75);
  EXPECT_LE(m.facial.States(), 6);
  EXPECT_EQ(m.vocal.States(), m.facial.States());
  EXPECT_EQ(m.vocal.Dims(), 44);
  EXPECT_EQ(m.facial.Dims(), 2 * m.face_space.components());
  EXPECT_GE(m.face_space.pca().kept_fraction(), 0.98);
  EXPECT_FALSE(m.reference_png.empty());
  EXPECT_EQ(m.reference_points.rows(), static_cast<int>(m.face_space.point_names().size()));
  EXPECT_EQ(m.provenance["clips"].size(), 4u);
  EXPECT_TRUE(m.provenance.contains("data_credit"));
  EXPECT_NE(m.provenance["data_credit"][0].get<std::string>().find("Cooke"), std::string::npos);

  const fs::path file = EvalDir() / "small.vxf";
  model::SaveModel(m, file);
  ASSERT_TRUE(fs::exists(file));
  const model::VoxfaceModel loaded = model::LoadModel(file);
  // The file holds the trained model exactly: saving what was loaded gives the same bytes.
  EXPECT_TRUE(model::SerializeModel(loaded) == model::SerializeModel(m));

  EvaluateOptions eo;
  eo.metrics = MetricsFor(loaded.face_space.point_names());
  eo.ridge.contexts = {0, 2};
  eo.ridge.folds = 2;
  const EvaluationReport r = EvaluateModel(loaded, c->test, c->train, eo);
  ASSERT_EQ(r.rows.size(), 8u);
  const std::vector<std::string> names = {"state_sequence", "vocal",     "action_units",
                                          "rest_face",      "vocal_conventional", "vocal_conventional_random",
                                          "ridge",          "vocal_discriminative"};
  for (size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(r.rows[i].name, names[i]);
    EXPECT_TRUE(Finite(r.rows[i].metrics)) << names[i];
    EXPECT_GT(r.rows[i].metrics.err, 0) << names[i];
    EXPECT_GE(r.rows[i].metrics.mouth_sd_ratio, 0) << names[i];
    EXPECT_EQ(r.rows[i].metrics.frames, 75) << names[i];
  }
  // Reconstructing the true motion through its own state sequence beats not modelling it:
  // both are compared with the same truth, and a 6-state HMM of the face cannot be worse than
  // the rest face (Err of the mean face alone would be 1).
  EXPECT_LT(r.rows[0].metrics.err, 1.0);
  // The vocal path must clearly beat the rest face: before clips were re-centred on the first
  // clip's mean face it scored 0.96, which "finite and positive" let through.
  EXPECT_LT(r.rows[1].metrics.err, 0.7) << "vocal err " << r.rows[1].metrics.err;
  EXPECT_DOUBLE_EQ(r.rows[3].metrics.err, 1.0) << "the rest face scores eq. 4's 1 by definition";
  EXPECT_GT(r.rows[3].metrics.vel_rmse_px, 0) << "the truth moves";
  EXPECT_TRUE(std::isfinite(r.entropy_rate_entropic_bits));
  EXPECT_TRUE(std::isfinite(r.entropy_rate_conventional_bits));
  EXPECT_TRUE(std::isfinite(r.entropy_rate_conventional_random_bits));
  EXPECT_GE(r.entropy_rate_conventional_random_bits, 0.0);
  EXPECT_GE(r.perplexity, 1.0);
  EXPECT_GE(r.perplexity_conventional_random, 1.0);
  EXPECT_EQ(r.states_conventional, 6);  // ML training never trims
  EXPECT_EQ(r.states_conventional_random, 6);
  // A different start gives a different model: the two conventional rows are not one row twice.
  EXPECT_NE(r.rows[4].metrics.err, r.rows[5].metrics.err);

  const nlohmann::json j = r.ToJson();
  for (const std::string& n : names)
    for (const char* metric : {"err", "rmse_px", "rmse_iod", "vel_rmse_px", "mouth_r", "mouth_sd_ratio"})
      EXPECT_TRUE(j["rows"][n][metric].is_number()) << n << " " << metric;
  EXPECT_TRUE(j["entropy_rate_bits"]["entropic"].is_number());
  EXPECT_TRUE(j["entropy_rate_bits"]["conventional"].is_number());
  EXPECT_DOUBLE_EQ(j["entropy_rate_bits"]["conventional_random"].get<double>(),
                   r.entropy_rate_conventional_random_bits);
  EXPECT_TRUE(j["perplexity"].is_number());
  EXPECT_EQ(j["states_conventional_random"].get<int>(), 6);
  EXPECT_NE(r.Table().find("vocal_conventional_random"), std::string::npos);
  EXPECT_NE(r.Table().find(fmt::format("conventional_random {:.4f}", r.entropy_rate_conventional_random_bits)),
            std::string::npos)
      << r.Table();
}

TEST(PipelineShared, TrainingIsDeterministicForASeed) {
  const SharedClips* c = Clips();
  if (!c) GTEST_SKIP() << "../shared not present";
  TrainModelOptions o = SmallOptions();
  o.hmm.max_iterations = 4;
  const TrainedModel a = TrainModel(c->train, o);
  const TrainedModel b = TrainModel(c->train, o);
  EXPECT_EQ(a.model.facial.transition, b.model.facial.transition);
  EXPECT_EQ(a.model.vocal.outputs[0].mean, b.model.vocal.outputs[0].mean);
  o.hmm.seed = 2;
  const TrainedModel other = TrainModel(c->train, o);
  EXPECT_FALSE(other.model.facial.States() == a.model.facial.States() &&
               other.model.facial.transition == a.model.facial.transition);
}

// The perturbed copies (augment/perturbation.h) reach the audio side only: each clip carries one
// feature matrix per copy on its own frame grid, the face side trains on the clips alone (the
// same facial HMM with or without copies), and the vocal HMM's densities move. The variance
// floors LoadClips found are recorded in the model's feature configuration.
TEST(PipelineShared, AudioCopiesReachOnlyTheVocalSide) {
  const SharedClips* c = Clips();
  if (!c) GTEST_SKIP() << "../shared not present";
  const size_t copies = augment::ParseRecipe(DefaultAugmentation()).size();
  ASSERT_GT(copies, 0u);
  for (const ClipData& clip : c->train) {
    ASSERT_EQ(clip.audio_copies.size(), copies) << clip.name;
    ASSERT_EQ(clip.audio_copy_names.size(), copies);
    for (const Eigen::MatrixXd& f : clip.audio_copies) {
      EXPECT_EQ(f.rows(), clip.features.rows());
      EXPECT_EQ(f.cols(), clip.features.cols());
      EXPECT_TRUE(f.allFinite());
      EXPECT_GT((f - clip.features).norm(), 0.1 * clip.features.norm()) << "a copy that is the clip";
    }
    EXPECT_EQ(clip.stddev_floor.size(), static_cast<size_t>(clip.features.cols()));
  }
  const std::vector<ClipData> heard = WithAudioCopies(c->train);
  ASSERT_EQ(heard.size(), c->train.size() * (1 + copies));
  EXPECT_EQ(heard[1].name, c->train[0].name + " [" + c->train[0].audio_copy_names[0] + "]");
  EXPECT_EQ(heard[1].points, c->train[0].points);

  TrainModelOptions o = SmallOptions();
  o.hmm.max_iterations = 4;
  const TrainedModel with = TrainModel(c->train, o);
  std::vector<ClipData> plain = c->train;
  for (ClipData& clip : plain) clip.audio_copies.clear(), clip.audio_copy_names.clear();
  const TrainedModel without = TrainModel(plain, o);
  EXPECT_EQ(with.model.facial.transition, without.model.facial.transition);
  EXPECT_NE(with.model.vocal.outputs[0].mean, without.model.vocal.outputs[0].mean);
  const nlohmann::json& config = with.model.feature_config;
  ASSERT_TRUE(config.contains("normalize_stddev_floor"));
  EXPECT_EQ(config["normalize_stddev_floor"].get<std::vector<double>>(), c->train[0].stddev_floor);
  EXPECT_EQ(with.model.provenance["options"]["augment"], DefaultAugmentation());
}

// The phonetic stream (train --phonetic) joins each clip's and copy's acoustic features as the
// last 15 columns, unscaled by the variance floors; the facial HMM does not see it, and the vocal
// means over the acoustic columns are those of the model trained without it (each state's mean is
// the same weighted average of the same frames), so --no-phonetic is the model without it.
TEST(PipelineShared, PhoneticStreamJoinsTheAcousticFeatures) {
  const SharedClips* c = Clips();
  if (!c) GTEST_SKIP() << "../shared not present";
  TrainModelOptions o = SmallOptions();
  o.hmm.max_iterations = 4;
  o.clips.features.phonetic = true;
  std::vector<ClipInput> in;
  for (const std::string& s : kTrain) in.push_back({Grid(s), ""});
  const std::vector<ClipData> clips = LoadClips(in, o.clips);
  const std::size_t d = c->train[0].feature_columns.size();
  for (std::size_t i = 0; i < clips.size(); ++i) {
    const ClipData& clip = clips[i];
    ASSERT_EQ(clip.feature_columns.size(), d + 15) << clip.name;
    EXPECT_EQ(clip.feature_columns[d], "ph_sil");
    EXPECT_EQ(clip.stddev_floor.size(), d);
    // The acoustic columns are the clip's without the stream, to the bit.
    EXPECT_EQ(Eigen::MatrixXd(clip.features.leftCols(static_cast<Eigen::Index>(d))), c->train[i].features);
    const Eigen::MatrixXd ph = clip.features.rightCols(15);
    EXPECT_LE(ph.maxCoeff(), std::log(1.01) + 1e-12);
    EXPECT_GE(ph.minCoeff(), std::log(0.01) - 1e-12);
    EXPECT_LT(ph.col(0).array().exp().mean(), 0.7) << "a spoken clip heard as silence";
    for (const Eigen::MatrixXd& copy : clip.audio_copies) EXPECT_EQ(copy.cols(), clip.features.cols());
  }
  // A clip's transcript (eval --transcripts) moves its phonetic columns, not its acoustic ones.
  const std::vector<ClipData> said = LoadClips({{Grid(kTrain[0]), "", "bin blue at f two now"}}, o.clips);
  const Eigen::Index da = static_cast<Eigen::Index>(d);
  EXPECT_EQ(Eigen::MatrixXd(said[0].features.leftCols(da)), Eigen::MatrixXd(clips[0].features.leftCols(da)));
  EXPECT_GT((said[0].features.rightCols(15) - clips[0].features.rightCols(15)).norm(), 0.1);
  const TrainedModel with = TrainModel(clips, o);
  o.clips.features.phonetic = false;
  const TrainedModel without = TrainModel(c->train, o);
  EXPECT_EQ(with.model.facial.transition, without.model.facial.transition);
  EXPECT_TRUE(with.model.feature_config.value("phonetic", false));
  EXPECT_EQ(with.model.provenance["options"]["phonetic"], true);
  runtime::AnimateOptions off;
  off.phonetic = false;
  const model::VoxfaceModel marginal = runtime::ModelFor(with.model, off);
  ASSERT_EQ(marginal.feature_columns, without.model.feature_columns);
  for (std::size_t i = 0; i < marginal.vocal.outputs.size(); ++i)
    EXPECT_TRUE(marginal.vocal.outputs[i].mean.isApprox(without.model.vocal.outputs[i].mean, 1e-9)) << "state " << i;
}

// eval --adapt scores the test clips through animate's front end: the training speaker's own
// clip keeps warp 1 (its pitch is the model's speaker's) but gets its fMLLR transform, so the
// vocal row moves and the state-sequence row (the truth's) does not; so does a warp by hand.
TEST(PipelineShared, EvalWithTheWarpScoresAnimatesFrontEnd) {
  if (Grid(kTest).empty()) GTEST_SKIP() << "../shared not present";
  const SharedClips* c = Clips();
  TrainModelOptions o = SmallOptions();
  o.hmm.max_iterations = 4;
  const model::VoxfaceModel m = TrainModel(c->train, o).model;
  EvaluateOptions e;
  e.baselines = false;
  e.metrics = MetricsFor(m.face_space.point_names());
  const EvaluationReport plain = EvaluateModelOnVideos(m, {{Grid(kTest), ""}}, e);
  e.animate.adapt = true;
  const EvaluationReport adapted = EvaluateModelOnVideos(m, {{Grid(kTest), ""}}, e);
  ASSERT_EQ(adapted.rows.size(), plain.rows.size());
  EXPECT_EQ(adapted.rows[0].metrics.err, plain.rows[0].metrics.err);  // state_sequence
  EXPECT_NE(adapted.rows[1].metrics.err, plain.rows[1].metrics.err);  // vocal
  EXPECT_TRUE(std::isfinite(adapted.rows[1].metrics.err));
  e.animate.adapt = false;
  e.animate.warp = 0.88;
  const EvaluationReport warped = EvaluateModelOnVideos(m, {{Grid(kTest), ""}}, e);
  EXPECT_EQ(warped.rows[0].metrics.err, plain.rows[0].metrics.err);  // state_sequence
  EXPECT_NE(warped.rows[1].metrics.err, plain.rows[1].metrics.err);  // vocal
}

TEST(PipelineShared, FewerFramesThanStatesNamesTheCounts) {
  const SharedClips* c = Clips();
  if (!c) GTEST_SKIP() << "../shared not present";
  TrainModelOptions o = SmallOptions();
  o.hmm.states = 100;
  try {
    TrainModel({c->train[0]}, o);
    FAIL() << "trained 100 states on 75 frames";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("75 frames in 1 clip(s) is fewer than the 100 HMM states"),
              std::string::npos) << e.what();
  }
}

TEST(PipelineShared, CliTrainThenEvalWritesModelAndReport) {
  if (Grid(kTest).empty()) GTEST_SKIP() << "../shared not present";
  const fs::path model = EvalDir() / "cli.vxf", report = EvalDir() / "report.json";
  fs::remove(model);
  fs::remove(report);
  const std::string cli = VOX_CLI_PATH;
  const auto [rc, out] = Shell(cli + " train " + Grid(kTrain[0]) + " " + Grid(kTrain[1]) +
                               " --states 4 --iterations 6 --seed 3 -o " + model.string());
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("train: clip 2/2"), std::string::npos) << out;
  EXPECT_NE(out.find("train: EM iteration"), std::string::npos) << out;
  EXPECT_NE(out.find("log-posterior"), std::string::npos) << out;
  ASSERT_TRUE(fs::exists(model));
  EXPECT_LT(fs::file_size(model), 5u << 20);

  const auto [rc2, out2] = Shell(cli + " eval --model " + model.string() + " " + Grid(kTest) +
                                 " --report " + report.string());
  ASSERT_EQ(rc2, 0) << out2;
  EXPECT_NE(out2.find("state_sequence"), std::string::npos) << out2;
  std::ifstream in(report);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["rows"].size(), 8u);
  EXPECT_TRUE(j["rows"].contains("vocal_conventional_random"));
  EXPECT_TRUE(j["rows"].contains("vocal_discriminative"));
  EXPECT_TRUE(j["discriminative"]["context"].is_number());
  for (const auto& [row, metrics] : j["rows"].items())
    for (const auto& [name, v] : metrics.items()) EXPECT_TRUE(v.is_number()) << row << " " << name;
  EXPECT_TRUE(j["entropy_rate_bits"]["conventional"].is_number());
  EXPECT_TRUE(j["entropy_rate_bits"]["conventional_random"].is_number());
  EXPECT_NE(out2.find("conventional_random"), std::string::npos) << out2;

  // --soft scores the vocal rows with the posterior-weighted trajectory: same table, and the
  // model-free rows (state sequence, action units) unchanged.
  const fs::path soft_report = EvalDir() / "report_soft.json";
  const auto [rc3, out3] = Shell(cli + " eval --soft --no-baselines --model " + model.string() + " " +
                                 Grid(kTest) + " --report " + soft_report.string());
  ASSERT_EQ(rc3, 0) << out3;
  std::ifstream soft_in(soft_report);
  const nlohmann::json js = nlohmann::json::parse(soft_in);
  EXPECT_EQ(js["rows"].size(), 4u) << "state_sequence, vocal, action_units, rest_face";
  EXPECT_DOUBLE_EQ(js["rows"]["state_sequence"]["err"].get<double>(),
                   j["rows"]["state_sequence"]["err"].get<double>());
  EXPECT_TRUE(js["rows"]["vocal"]["err"].is_number());
}

TEST(Evaluate, MetricPointsFollowThePointSet) {
  const eval::MetricsOptions ours = MetricsFor({"eye_l_outer", "eye_r_outer", "lip_upper_mid", "lip_lower_mid"});
  EXPECT_EQ(ours.left_eye, "eye_l_outer");
  EXPECT_EQ(ours.upper_lip, "lip_upper_mid");
  // The 68-point set shares the eye corners' names and opens at its inner lips (62, 66).
  const eval::MetricsOptions ibug = MetricsFor(track::ibug68::Names());
  EXPECT_EQ(ibug.left_eye, "eye_l_outer");
  EXPECT_EQ(ibug.right_eye, "eye_r_outer");
  EXPECT_EQ(ibug.upper_lip, "lip_inner_upper_mid");
  EXPECT_EQ(ibug.lower_lip, "lip_inner_lower_mid");
}

TEST(Evaluate, ReportJsonHasTheIssueLayout) {
  EvaluationReport r;
  r.clips = {"a.mpg"};
  r.frames = 10;
  eval::TrajectoryMetrics m;
  m.err = 0.25, m.rmse_px = 1.5, m.rmse_iod = 0.02, m.vel_rmse_px = 0.5, m.mouth_r = 0.7;
  r.rows = {{"state_sequence", m}, {"vocal", m}};
  r.entropy_rate_entropic_bits = 0.01;
  r.perplexity = 2.19;
  const nlohmann::json j = r.ToJson();
  EXPECT_DOUBLE_EQ(j["rows"]["vocal"]["err"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(j["rows"]["state_sequence"]["mouth_r"].get<double>(), 0.7);
  EXPECT_DOUBLE_EQ(j["entropy_rate_bits"]["entropic"].get<double>(), 0.01);
  EXPECT_FALSE(j["entropy_rate_bits"].contains("conventional"));  // none computed
  EXPECT_FALSE(j["entropy_rate_bits"].contains("conventional_random"));
  EXPECT_EQ(r.Table().find("conventional_random"), std::string::npos);
  EXPECT_DOUBLE_EQ(j["perplexity"].get<double>(), 2.19);
  EXPECT_NE(r.Table().find("0.2500"), std::string::npos);
}

// With the baselines, JSON and table carry all three entropy rates, perplexities and state
// counts, and the longest row name keeps the table's columns aligned.
TEST(Evaluate, ReportWithBaselinesGivesEveryEntropyRate) {
  EvaluationReport r;
  r.clips = {"a.mpg"};
  r.frames = 10;
  eval::TrajectoryMetrics m;
  m.err = 0.25, m.rmse_px = 1.5, m.rmse_iod = 0.02, m.vel_rmse_px = 0.5, m.mouth_r = 0.7;
  r.rows = {{"vocal", m}, {"vocal_conventional_random", m}};
  r.has_conventional = true;
  r.entropy_rate_entropic_bits = 0.125;
  r.entropy_rate_conventional_bits = 0.25;
  r.entropy_rate_conventional_random_bits = 0.875;
  r.perplexity = 1.5, r.perplexity_conventional = 2.5, r.perplexity_conventional_random = 7.25;
  r.states = 20, r.states_conventional = 24, r.states_conventional_random = 24;
  const nlohmann::json j = r.ToJson();
  EXPECT_DOUBLE_EQ(j["entropy_rate_bits"]["entropic"].get<double>(), 0.125);
  EXPECT_DOUBLE_EQ(j["entropy_rate_bits"]["conventional"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(j["entropy_rate_bits"]["conventional_random"].get<double>(), 0.875);
  EXPECT_DOUBLE_EQ(j["perplexity_conventional_random"].get<double>(), 7.25);
  EXPECT_EQ(j["states_conventional_random"].get<int>(), 24);
  const std::string t = r.Table();
  EXPECT_NE(t.find("entropic 0.1250, conventional 0.2500, conventional_random 0.8750 bits/frame"),
            std::string::npos) << t;
  EXPECT_NE(t.find("conventional_random 7.250 (24 states)"), std::string::npos) << t;
  // Both rows' err column ends at the same offset in their lines.
  const size_t a = t.find("\nvocal "), b = t.find("\nvocal_conventional_random ");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(t.find("0.2500", a) - a, t.find("0.2500", b) - b) << t;
}

}  // namespace
}  // namespace vox::pipeline
