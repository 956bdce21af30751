// The animation controls on known faces: measures move by the displacement put in, calibration
// percentiles are the order statistics, each ARKit shape answers to its own motion (and the
// subject's left is the image's right), visemes sum to 1 and pick the articulation, mouth shapes
// follow their thresholds, and the files have the layouts their readers expect.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "controls/arkit.h"
#include "controls/calibration.h"
#include "controls/controls.h"
#include "export/controls_files.h"
#include "controls/face_measures.h"
#include "core/error.h"
#include "model/voxface_model.h"

namespace vox::controls {
namespace {

const model::VoxfaceModel& DefaultModel() {
  static const model::VoxfaceModel m = model::LoadModel(std::string(VOX_SOURCE_DIR) + "/models/default.vxf");
  return m;
}

int Point(const std::string& name) {
  const auto& n = DefaultModel().face_space.point_names();
  return static_cast<int>(std::find(n.begin(), n.end(), name) - n.begin());
}

// The rest face with `name` moved by (dx, dy) pixels.
Eigen::RowVectorXd Moved(Eigen::RowVectorXd face, const std::string& name, double dx, double dy) {
  face(2 * Point(name)) += dx;
  face(2 * Point(name) + 1) += dy;
  return face;
}

TEST(FaceMeasures, MoveByTheDisplacementInIodUnits) {
  const face::FaceSpace& s = DefaultModel().face_space;
  const FaceMeasurer m(s.point_names(), s.mean_face());
  const double iod = m.iod_px();
  ASSERT_GT(iod, 20);
  Eigen::MatrixXd two(2, s.mean_face().size());
  two.row(0) = s.mean_face();
  // The lower inner-lip middle 3 px down: the opening (mean of three pairs) grows by 1 px.
  two.row(1) = Moved(s.mean_face(), "lip_inner_lower_mid", 0, 3);
  const Eigen::MatrixXd v = m.Compute(two);
  EXPECT_NEAR(v(1, int(Measure::kOpen)) - v(0, int(Measure::kOpen)), 1.0 / iod, 0.05 / iod);
  EXPECT_NEAR(v(1, int(Measure::kWidth)), v(0, int(Measure::kWidth)), 1e-12);
  // The image-right corner 2 px outward: width and that corner's stretch grow by 2 px and 1 px
  // (the corner's offset from the lip middles' centre).
  two.row(1) = Moved(s.mean_face(), "mouth_r", 2, 0);
  const Eigen::MatrixXd w = m.Compute(two);
  EXPECT_NEAR(w(1, int(Measure::kWidth)) - w(0, int(Measure::kWidth)), 2 / iod, 0.1 / iod);
  EXPECT_NEAR(w(1, int(Measure::kCornerOutR)) - w(0, int(Measure::kCornerOutR)), 2 / iod, 0.1 / iod);
  EXPECT_NEAR(w(1, int(Measure::kCornerOutL)), w(0, int(Measure::kCornerOutL)), 1e-12);
  for (int k = 0; k < kMeasureCount; ++k) EXPECT_TRUE(m.available(static_cast<Measure>(k))) << MeasureNames()[k];
}

TEST(Calibration, PercentilesAreTheOrderStatistics) {
  Eigen::MatrixXd x(101, kMeasureCount);
  for (int i = 0; i < 101; ++i) x.row(i).setConstant(100 - i);  // 100..0, unsorted order
  const Calibration c = Calibrate(x);
  // Hazen positions: percentile p of 0..100 is p * 101/100 - 0.5 ... within half a step of p.
  EXPECT_NEAR(c.At(Measure::kOpen, 50), 50, 1e-9);
  EXPECT_NEAR(c.At(Measure::kOpen, 1), 0.51, 1e-9);
  EXPECT_NEAR(c.At(Measure::kOpen, 99), 99.49, 1e-9);
  // Weights: a frame of weight 3 counts as three. Of 4 units, 0 sits at 1.5 and 1 at 3.5:
  // the 25th percentile (1 unit) is 0, the median (2 units) a quarter of the way to 1.
  Eigen::MatrixXd y(2, kMeasureCount);
  y.row(0).setConstant(0);
  y.row(1).setConstant(1);
  const Calibration w = Calibrate(y, Eigen::Vector2d(3, 1));
  EXPECT_NEAR(w.At(Measure::kJaw, 25), 0, 1e-12);
  EXPECT_NEAR(w.At(Measure::kJaw, 50), 0.25, 1e-12);
  const Calibration back = Calibration::FromJson(c.ToJson());
  EXPECT_EQ(back.percentiles, c.percentiles);
  nlohmann::json bad = c.ToJson();
  bad["measures"]["open"][3] = -1000;  // not ascending
  EXPECT_THROW(Calibration::FromJson(bad), Error);
  EXPECT_THROW(Calibrate(Eigen::MatrixXd(0, kMeasureCount)), Error);
}

TEST(Calibration, TheDefaultModelCarriesItsTrainingFrames) {
  EXPECT_EQ(ModelCalibration(DefaultModel()).source, "training_frames");
  model::VoxfaceModel old = DefaultModel();
  old.provenance.erase("controls_calibration");
  const Calibration c = ModelCalibration(old);
  EXPECT_EQ(c.source, "hmm_states");
  // The estimate from the facial states against what it estimates: the training frames' own
  // percentiles, which the same model carries. Each measure's median within a quarter of the
  // frames' 1st-99th percentile range of theirs, and every percentile inside the range of the
  // states' mean faces' measures (computed here from the states, not through the calibration).
  const Calibration frames = ModelCalibration(DefaultModel());
  const model::VoxfaceModel& m = DefaultModel();
  Eigen::MatrixXd means(m.facial.States(), m.face_space.components());
  for (int s = 0; s < m.facial.States(); ++s)
    means.row(s) = m.facial.outputs[static_cast<std::size_t>(s)].mean.head(m.face_space.components()).transpose();
  const Eigen::MatrixXd states =
      FaceMeasurer(m.face_space.point_names(), m.face_space.mean_face()).Compute(m.face_space.ToPoints(means));
  for (int k = 0; k < kMeasureCount; ++k) {
    const auto measure = static_cast<Measure>(k);
    const double range = frames.At(measure, 99) - frames.At(measure, 1);
    EXPECT_GT(range, 0) << MeasureNames()[k];
    EXPECT_NEAR(c.At(measure, 50), frames.At(measure, 50), 0.25 * range) << MeasureNames()[k];
    EXPECT_LE(c.At(measure, 1), c.At(measure, 50)) << MeasureNames()[k];
    EXPECT_LE(c.At(measure, 50), c.At(measure, 99)) << MeasureNames()[k];
    EXPECT_GE(c.At(measure, 1), states.col(k).minCoeff() - 1e-12) << MeasureNames()[k];
    EXPECT_LE(c.At(measure, 99), states.col(k).maxCoeff() + 1e-12) << MeasureNames()[k];
  }
}

// A model's provenance is its sender's JSON: fields of the wrong type are one vox::Error naming
// the field, not nlohmann's type_error (fuzz_provenance; the occupancy by reading the same code).
TEST(Calibration, ProvenanceFieldsOfTheWrongTypeAreErrors) {
  nlohmann::json calibration = DefaultModel().provenance["controls_calibration"];
  calibration["source"] = 1;
  try {
    Calibration::FromJson(calibration);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(DescribeException(e), "controls calibration: 'source' is not a string");
  }
  model::VoxfaceModel old = DefaultModel();
  old.provenance.erase("controls_calibration");
  old.provenance["vocal_remap"]["occupancy"] = std::vector<std::string>(old.facial.States(), "many");
  try {
    ModelCalibration(old);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "model provenance: vocal_remap occupancy of state 0 is not a number");
  }
}

TEST(Arkit, EachShapeAnswersToItsOwnMotionOnTheSubjectsSide) {
  const model::VoxfaceModel& m = DefaultModel();
  const face::FaceSpace& s = m.face_space;
  const Calibration cal = ModelCalibration(m);
  const FaceMeasurer fm(s.point_names(), s.mean_face());
  auto shapes = [&](const Eigen::RowVectorXd& face) {
    Eigen::MatrixXd one = face;
    return ArkitBlendshapes(fm.Compute(one), cal, fm);
  };
  auto at = [](const std::string& n) {
    return static_cast<int>(std::find(ArkitNames().begin(), ArkitNames().end(), n) - ArkitNames().begin());
  };
  ASSERT_EQ(ArkitNames().size(), 52u);
  const Eigen::MatrixXd rest = shapes(s.mean_face());
  EXPECT_TRUE((rest.array() >= 0).all() && (rest.array() <= 1).all());
  // The chin 15 px down opens the jaw.
  EXPECT_GT(shapes(Moved(s.mean_face(), "chin", 0, 15))(0, at("jawOpen")), rest(0, at("jawOpen")) + 0.3);
  // The image-right corner up: the subject's LEFT smile rises, the right one does not.
  const Eigen::MatrixXd smile = shapes(Moved(s.mean_face(), "mouth_r", 0, -4));
  EXPECT_GT(smile(0, at("mouthSmileLeft")), rest(0, at("mouthSmileLeft")) + 0.3);
  EXPECT_NEAR(smile(0, at("mouthSmileRight")), rest(0, at("mouthSmileRight")), 1e-9);
  // Eye lids together on the image-left eye: the subject's right eye blinks.
  Eigen::RowVectorXd blink = Moved(s.mean_face(), "eye_l_upper_outer", 0, 3);
  blink = Moved(blink, "eye_l_upper_inner", 0, 3);
  EXPECT_GT(shapes(blink)(0, at("eyeBlinkRight")), 0.5);
  EXPECT_NEAR(shapes(blink)(0, at("eyeBlinkLeft")), rest(0, at("eyeBlinkLeft")), 1e-9);
  for (const std::string& n : UndrivenArkit(fm)) EXPECT_EQ(rest(0, at(n)), 0) << n;
  EXPECT_EQ(LiveLinkName("jawOpen"), "JawOpen");
}

TEST(Controls, VisemesSumToOneAndPickTheArticulation) {
  MouthFeatures f;
  f.open = Eigen::Vector4d(0, 0.95, 0.25, 0.5);
  f.round = Eigen::Vector4d(0, 0, 1, 0);
  f.spread = Eigen::Vector4d(0, 0.2, 0, 0);
  f.tuck = Eigen::Vector4d(0.2, 0, 0, 0);
  f.voiced = Eigen::Vector4d(1, 1, 1, 0);
  const Eigen::MatrixXd v = Visemes(f);
  const std::vector<std::string>& n = VisemeNames();
  auto top = [&](int t) {
    Eigen::Index k;
    v.row(t).maxCoeff(&k);
    return n[static_cast<std::size_t>(k)];
  };
  for (int t = 0; t < 4; ++t) EXPECT_NEAR(v.row(t).sum(), 1, 1e-12);
  EXPECT_EQ(top(0), "PP");
  EXPECT_EQ(top(1), "aa");
  EXPECT_EQ(top(2), "ou");
  EXPECT_EQ(top(3), "sil");
  EXPECT_DOUBLE_EQ(v(3, 0), 1.0);
  const std::vector<MouthShape> s = ChooseMouthShapes(f);
  EXPECT_EQ(s[0], MouthShape::A);
  EXPECT_EQ(s[1], MouthShape::D);
  EXPECT_EQ(s[2], MouthShape::F);
  EXPECT_EQ(s[3], MouthShape::X);
}

TEST(Controls, VoicingSplitsSpeechFromSilence) {
  const model::VoxfaceModel& m = DefaultModel();
  Eigen::MatrixXd pts(40, m.face_space.mean_face().size());
  pts.rowwise() = m.face_space.mean_face();
  Eigen::VectorXd energy = Eigen::VectorXd::Constant(40, 22.0);  // a quiet room
  energy.segment(10, 20).setConstant(28.0);                     // 0.8 s of speech
  const Controls c = ComputeControls(m, pts, energy, 25);
  EXPECT_LT(c.voiced(2), 0.1);
  EXPECT_GT(c.voiced(20), 0.9);
  EXPECT_EQ(c.shapes[2], MouthShape::X);
  EXPECT_NE(c.shapes[20], MouthShape::X);
  ASSERT_FALSE(c.cues.empty());
  EXPECT_EQ(c.cues.front().shape, MouthShape::X);
  EXPECT_NEAR(c.cues.back().end, 1.6, 1e-9);
  EXPECT_EQ(c.action_units.size(), static_cast<std::size_t>(c.action_unit_values.cols()));
  // Flat energy (no silence to tell apart): every frame is speech.
  const Controls flat = ComputeControls(m, pts, Eigen::VectorXd::Constant(40, 25.0), 25);
  EXPECT_TRUE((flat.voiced.array() == 1).all());
  // Unless it is the energy of digital silence (or within the margin of it): then every frame
  // is silence, and the cues are X alone.
  ControlOptions o;
  o.voicing.silence_energy = 11.5;
  const Controls digital = ComputeControls(m, pts, Eigen::VectorXd::Constant(40, 11.5), 25, o);
  EXPECT_TRUE((digital.voiced.array() == 0).all());
  for (const MouthCue& cue : digital.cues) EXPECT_EQ(cue.shape, MouthShape::X);
  const Controls hiss = ComputeControls(m, pts, Eigen::VectorXd::Constant(40, 11.5 + 2.0), 25, o);
  EXPECT_TRUE((hiss.voiced.array() == 0).all());
  EXPECT_TRUE((ComputeControls(m, pts, Eigen::VectorXd::Constant(40, 25.0), 25, o).voiced.array() == 1).all());
  // Speech after digital silence: the silent frames are silent, the rest as before.
  Eigen::VectorXd after = Eigen::VectorXd::Constant(40, 11.5);
  after.segment(20, 20).setConstant(28.0);
  const Controls mixed = ComputeControls(m, pts, after, 25, o);
  EXPECT_LT(mixed.voiced(5), 0.01);
  EXPECT_GT(mixed.voiced(30), 0.99);
  o.voicing.silence_margin = -1;
  EXPECT_THROW(o.voicing.Validate(), Error);
}

// A breath (issue 23 point 2): as loud as the speech, but with no periodic frame near it. Sound
// more than periodic_reach frames from any periodic frame is silence; the consonants next to a
// vowel keep their voicing.
TEST(Controls, SoundFarFromAnyVoiceIsABreath) {
  const model::VoxfaceModel& m = DefaultModel();
  Eigen::MatrixXd pts(60, m.face_space.mean_face().size());
  pts.rowwise() = m.face_space.mean_face();
  Eigen::VectorXd energy = Eigen::VectorXd::Constant(60, 28.0);  // speech level throughout ...
  energy.head(5).setConstant(22.0);                              // after a quiet room
  Eigen::VectorXd periodicity = Eigen::VectorXd::Constant(60, 0.2);
  periodicity.segment(5, 15).setConstant(0.9);   // a phrase, frames 5-19
  periodicity.segment(45, 15).setConstant(0.9);  // and another, frames 45-59; between: a breath
  const VoicingOptions defaults;
  ASSERT_EQ(defaults.periodic_reach, 6);
  const Controls energy_only = ComputeControls(m, pts, energy, 25);
  EXPECT_TRUE((energy_only.voiced.segment(20, 25).array() == 1).all()) << "the energy alone hears speech";
  const Controls c = ComputeControls(m, pts, VoiceEvidence(energy, periodicity), 25);
  // Within reach of the phrases (frames 20-25 and 39-44, less the smoothing's 2): voiced.
  EXPECT_EQ(c.voiced(21), 1.0);
  EXPECT_EQ(c.voiced(43), 1.0);
  // Beyond it: the breath, frames 26-38, reads silent (the 5-frame average reaches 2 in).
  for (Eigen::Index t = 28; t <= 36; ++t) {
    EXPECT_EQ(c.voiced(t), 0.0) << t;
    EXPECT_EQ(c.opening(t), 0.0) << t;
    EXPECT_EQ(c.shapes[static_cast<std::size_t>(t)], MouthShape::X) << t;
  }
  EXPECT_EQ(c.voiced.segment(5, 15), energy_only.voiced.segment(5, 15));  // the phrases unchanged
  // Periodicity of another length is a caller's mistake, named.
  EXPECT_THROW(ComputeControls(m, pts, VoiceEvidence(energy, periodicity.head(10)), 25), Error);
  ControlOptions bad;
  bad.voicing.periodic_threshold = 1.5;
  EXPECT_THROW(bad.voicing.Validate(), OptionError);
}

// Live Link Face's CSV export as the app writes it and its readers (Unreal's importer, the Blender
// receivers) index it: Timecode, BlendShapeCount, the 52 ARKit shapes in the app's own order (not
// ARKit's alphabetical one), then head and eye rotations: 63 columns, BlendShapeCount 61. The
// header below is the app's, as published Live Link Face readers spell it out in full.
const char kLiveLinkFaceHeader[] =
    "Timecode,BlendShapeCount,EyeBlinkLeft,EyeLookDownLeft,EyeLookInLeft,EyeLookOutLeft,EyeLookUpLeft,"
    "EyeSquintLeft,EyeWideLeft,EyeBlinkRight,EyeLookDownRight,EyeLookInRight,EyeLookOutRight,EyeLookUpRight,"
    "EyeSquintRight,EyeWideRight,JawForward,JawRight,JawLeft,JawOpen,MouthClose,MouthFunnel,MouthPucker,"
    "MouthRight,MouthLeft,MouthSmileLeft,MouthSmileRight,MouthFrownLeft,MouthFrownRight,MouthDimpleLeft,"
    "MouthDimpleRight,MouthStretchLeft,MouthStretchRight,MouthRollLower,MouthRollUpper,MouthShrugLower,"
    "MouthShrugUpper,MouthPressLeft,MouthPressRight,MouthLowerDownLeft,MouthLowerDownRight,MouthUpperUpLeft,"
    "MouthUpperUpRight,BrowDownLeft,BrowDownRight,BrowInnerUp,BrowOuterUpLeft,BrowOuterUpRight,CheekPuff,"
    "CheekSquintLeft,CheekSquintRight,NoseSneerLeft,NoseSneerRight,TongueOut,HeadYaw,HeadPitch,HeadRoll,"
    "LeftEyeYaw,LeftEyePitch,LeftEyeRoll,RightEyeYaw,RightEyePitch,RightEyeRoll";

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

TEST(ControlsWriter, LiveLinkLayoutAndTimecodes) {
  EXPECT_EQ(exporting::LiveLinkTimecode(0, 25), "00:00:00:00.000");
  EXPECT_EQ(exporting::LiveLinkTimecode(27, 25), "00:00:01:02.000");
  EXPECT_EQ(exporting::LiveLinkTimecode(25 * 3661, 25), "01:01:01:00.000");
  EXPECT_EQ(exporting::LiveLinkTimecode(1, 30000.0 / 1001), "00:00:00:01.000");
  // Three faces that drive different shapes: rest, the jaw open, a smile on the subject's left.
  const model::VoxfaceModel& m = DefaultModel();
  const Eigen::RowVectorXd rest = m.face_space.mean_face();
  Eigen::MatrixXd pts(3, rest.size());
  pts.row(0) = rest;
  pts.row(1) = Moved(rest, "chin", 0, 15);
  pts.row(2) = Moved(rest, "mouth_r", 0, -4);  // the image's right corner: the subject's left
  const Controls c = ComputeControls(m, pts, {}, 25);
  std::ostringstream csv;
  exporting::WriteLiveLinkCsv(c, 25, csv);
  std::istringstream in(csv.str());
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header, kLiveLinkFaceHeader);
  const std::vector<std::string> names = SplitCsv(kLiveLinkFaceHeader);
  ASSERT_EQ(names.size(), 63u);
  const std::vector<std::string>& arkit = ArkitNames();
  for (int t = 0; t < 3; ++t) {
    ASSERT_TRUE(std::getline(in, row)) << t;
    const std::vector<std::string> cells = SplitCsv(row);
    ASSERT_EQ(cells.size(), 63u) << row;
    EXPECT_EQ(cells[0], "00:00:00:0" + std::to_string(t) + ".000");
    EXPECT_EQ(cells[1], "61");
    // Each shape's column holds the value of the ARKit shape of that name (PascalCase there,
    // camelCase in ARKit), to the file's 6 decimals; the 9 rotations are 0 (voxface has no head
    // pose).
    for (std::size_t k = 2; k < 54; ++k) {
      const std::string name = std::string(1, static_cast<char>(std::tolower(names[k][0]))) + names[k].substr(1);
      const auto at = std::find(arkit.begin(), arkit.end(), name) - arkit.begin();
      ASSERT_LT(at, static_cast<long>(arkit.size())) << name;
      EXPECT_NEAR(std::stod(cells[k]), c.blendshapes(t, at), 5e-7 + 1e-12) << names[k] << " frame " << t;
    }
    for (std::size_t k = 54; k < 63; ++k) EXPECT_EQ(cells[k], "0.000000") << names[k];
  }
  EXPECT_FALSE(std::getline(in, row)) << "a row past the frames: " << row;
  const auto col = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) - names.begin(); };
  const auto value = [&](int t, const std::string& n) {
    std::string line;
    std::istringstream again(csv.str());
    for (int i = 0; i <= t + 1; ++i) std::getline(again, line);
    return std::stod(SplitCsv(line)[static_cast<std::size_t>(col(n))]);
  };
  EXPECT_GT(value(1, "JawOpen"), value(0, "JawOpen") + 0.3);  // the chin 15 px down
  EXPECT_GT(value(2, "MouthSmileLeft"), value(2, "MouthSmileRight"));  // the subject's left corner up

  std::ostringstream json;
  exporting::WriteControlsJson(c, 25, json);
  const nlohmann::json j = nlohmann::json::parse(json.str());
  ASSERT_EQ(j["frames"].size(), 3u);
  EXPECT_EQ(j["blendshape_names"], nlohmann::json(arkit));
  for (int t = 0; t < 3; ++t) {
    const nlohmann::json& f = j["frames"][static_cast<std::size_t>(t)];
    ASSERT_EQ(f["blendshapes"].size(), 52u);
    for (std::size_t k = 0; k < 52; ++k)
      EXPECT_NEAR(f["blendshapes"][k].get<double>(), c.blendshapes(t, static_cast<Eigen::Index>(k)), 5e-5) << arkit[k];
    ASSERT_EQ(f["visemes"].size(), 15u);
    double sum = 0;
    for (const auto& v : f["visemes"]) sum += v.get<double>();
    EXPECT_NEAR(sum, 1, 1e-3) << "frame " << t;
  }
}

}  // namespace
}  // namespace vox::controls
