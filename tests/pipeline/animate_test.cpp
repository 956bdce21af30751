#include "runtime/animate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "pipeline/animate_test_util.h"
#include "export/motion_files.h"
#include "export/registry.h"

namespace vox::pipeline {
namespace {

using testing::LipGap;
using testing::MemorySource;
using testing::Recording;
using testing::TestModel;

runtime::Animation Animate(const std::vector<float>& samples, bool soft = false) {
  runtime::AnimateOptions options;
  options.soft = soft;
  const runtime::Animator animator(TestModel(), options);
  auto source = MemorySource(samples);
  return animator.Run(*source);
}

TEST(Animate, DigitalSilenceGivesAStillClosedMouth) {
  const model::VoxfaceModel& m = TestModel();
  const runtime::Animation a = Animate(std::vector<float>(2 * testing::kRate, 0.0f));
  ASSERT_EQ(a.frames(), 50);
  ASSERT_EQ(a.points.cols(), 6);
  EXPECT_EQ(a.point_names, m.face_space.point_names());
  // One state throughout: the closed-mouth (silence) state, and the face sits on its mean.
  const int s = a.states.front();
  for (int st : a.states) EXPECT_EQ(st, s);
  const int k = m.face_space.components();
  const Eigen::RowVectorXd closed =
      m.face_space.ToPoints(m.facial.outputs[static_cast<std::size_t>(s)].mean.head(k).transpose());
  EXPECT_NEAR(LipGap(closed), testing::kClosed, 0.5);
  for (int t = 0; t < a.frames(); ++t) {
    EXPECT_NEAR(LipGap(a.points.row(t)), testing::kClosed, 0.5) << t;
    EXPECT_LT((a.points.row(t) - closed).cwiseAbs().maxCoeff(), 0.05) << t;
    EXPECT_GT(a.confidence(t), 0.99);
  }
}

TEST(Animate, ATonePassageOpensTheMouth) {
  // New tones (other pitches than in training) between silences.
  const runtime::Animation a = Animate(Recording({0.8, 1.2, 0.8}, 190));
  ASSERT_EQ(a.frames(), 70);
  EXPECT_NEAR(LipGap(a.points.row(10)), testing::kClosed, 1.0);
  EXPECT_NEAR(LipGap(a.points.row(35)), testing::kOpen, 1.5);
  EXPECT_NEAR(LipGap(a.points.row(65)), testing::kClosed, 1.0);
  EXPECT_NE(a.states[10], a.states[35]);
  EXPECT_EQ(a.samples, 2.8 * testing::kRate);
  for (int t = 0; t < a.frames(); ++t) {
    EXPECT_GE(a.confidence(t), 0.0);
    EXPECT_LE(a.confidence(t), 1.0 + 1e-12);
  }
  // The soft (occupancy-weighted) trajectory agrees where the states are certain.
  const runtime::Animation soft = Animate(Recording({0.8, 1.2, 0.8}, 190), true);
  EXPECT_EQ(soft.states, a.states);
  EXPECT_NEAR(LipGap(soft.points.row(35)), LipGap(a.points.row(35)), 0.5);
}

// Issue 22: with per-utterance normalisation the recording's level drops out of what the model
// hears (the log energy and c0 move by a constant), while the controls still get the raw energy.
TEST(Animate, NormalisedFeaturesIgnoreTheLevelAndKeepTheRawEnergy) {
  const runtime::Animator animator(testing::NormalizedTestModel(), {});
  const std::vector<float> loud = Recording({0.8, 1.2, 0.8}, 190);
  std::vector<float> quiet = loud;
  for (float& v : quiet) v *= 0.1f;
  auto s1 = MemorySource(loud), s2 = MemorySource(quiet);
  const runtime::Animation a = animator.Run(*s1), b = animator.Run(*s2);
  ASSERT_EQ(a.frames(), 70);
  EXPECT_NEAR(LipGap(a.points.row(10)), testing::kClosed, 1.0);
  EXPECT_NEAR(LipGap(a.points.row(35)), testing::kOpen, 1.5);
  // The same mouth, frame by frame, away from the tone's edges (frames 20 and 50): the dither
  // floor is 20 dB nearer the quiet tone, so its onset reads a frame or three later.
  for (int t = 0; t < a.frames(); ++t) {
    if (std::abs(t - 20) > 3 && std::abs(t - 50) > 3) {
      EXPECT_NEAR(LipGap(a.points.row(t)), LipGap(b.points.row(t)), 1.0) << "frame " << t;
    }
  }
  // The raw log energy (natural log, 16-bit units): 20 dB quieter is ln(100) lower in the tone.
  ASSERT_EQ(a.energy.size(), a.frames());
  ASSERT_EQ(b.energy.size(), b.frames());
  EXPECT_NEAR(a.energy(35) - b.energy(35), std::log(100.0), 0.05);
  EXPECT_GT(a.energy(35), a.energy(10) + 5);  // speech stands above the silence
}

TEST(Animate, GainScalesTheMotionAboutTheRestFace) {
  const model::VoxfaceModel& m = TestModel();
  const std::vector<float> audio = Recording({0.8, 1.2, 0.8}, 190);
  runtime::AnimateOptions twice;
  twice.gain = 2.0;
  const runtime::Animator plain(m, {}), doubled(m, twice);
  auto s1 = MemorySource(audio), s2 = MemorySource(audio);
  const runtime::Animation a = plain.Run(*s1), b = doubled.Run(*s2);
  EXPECT_EQ(a.states, b.states);
  EXPECT_EQ(a.confidence, b.confidence);
  const Eigen::RowVectorXd& rest = m.face_space.mean_face();
  for (int t = 0; t < a.frames(); ++t)
    EXPECT_LT(((b.points.row(t) - rest) - 2.0 * (a.points.row(t) - rest)).cwiseAbs().maxCoeff(), 1e-9)
        << t;
  for (double bad : {0.0, -1.0, 11.0, std::nan("")}) {
    runtime::AnimateOptions o;
    o.gain = bad;
    EXPECT_THROW(runtime::Animator(m, o), Error) << bad;
  }
}

TEST(Animate, AudioShorterThanOneFrameIsAnError) {
  for (std::size_t n : {std::size_t{0}, std::size_t{500}}) {
    try {
      Animate(std::vector<float>(n, 0.1f));
      FAIL() << n;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("memory.wav: audio is"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("shorter than one frame (0.040 s at 25 fps)"),
                std::string::npos) << e.what();
    }
  }
  // Exactly one frame's worth animates one frame.
  EXPECT_EQ(Animate(std::vector<float>(640, 0.0f)).frames(), 1);
}

TEST(Animate, ModelFileRoundTripAnimatesIdentically) {
  const auto path = std::filesystem::temp_directory_path() / "voxface_animate_roundtrip.vxf";
  model::SaveModel(TestModel(), path);
  const model::VoxfaceModel loaded = model::LoadModel(path);
  const std::vector<float> audio = Recording({0.4, 0.6}, 170);
  const runtime::Animator a(TestModel(), {}), b(loaded, {});
  auto s1 = MemorySource(audio), s2 = MemorySource(audio);
  const runtime::Animation x = a.Run(*s1), y = b.Run(*s2);
  EXPECT_EQ(x.states, y.states);
  EXPECT_EQ(x.points, y.points);
  std::filesystem::remove(path);
}

TEST(MotionWriter, JsonAndCsvCarryEveryFrame) {
  const runtime::Animation a = Animate(Recording({0.4, 0.4}, 160));
  std::ostringstream js, csv;
  exporting::WriteMotionJson(a, js);
  const nlohmann::json j = nlohmann::json::parse(js.str());
  EXPECT_EQ(j.at("fps").get<double>(), 25.0);
  EXPECT_EQ(j.at("point_names"), nlohmann::json(a.point_names));
  ASSERT_EQ(j.at("frames").size(), static_cast<std::size_t>(a.frames()));
  const nlohmann::json& f = j.at("frames")[7];
  EXPECT_EQ(f.at("frame").get<int>(), 7);
  EXPECT_NEAR(f.at("time").get<double>(), 0.28, 1e-9);
  EXPECT_EQ(f.at("state").get<int>(), a.states[7]);
  EXPECT_NEAR(f.at("confidence").get<double>(), a.confidence(7), 1e-5);
  EXPECT_NEAR(f.at("points").at("jaw")[1].get<double>(), a.points(7, 5), 1e-3);
  exporting::WriteMotionCsv(a, csv);
  std::istringstream lines(csv.str());
  std::string header, row;
  std::getline(lines, header);
  EXPECT_EQ(header, "frame,time,state,confidence,lip_top_x,lip_top_y,lip_bottom_x,lip_bottom_y,"
                    "jaw_x,jaw_y");
  int rows = 0;
  while (std::getline(lines, row)) ++rows;
  EXPECT_EQ(rows, a.frames());
  // The registry's "csv" format by its extension, any case; an unknown one names the path.
  const std::shared_ptr<const exporting::Format> csv_format = exporting::FindFormat("x/OUT.CSV");
  EXPECT_EQ(csv_format->name(), "csv");
  EXPECT_EQ(exporting::FindFormat("x/OUT.JSON")->name(), "json");
  EXPECT_THROW(exporting::FindFormat("out.txt"), Error);
  const auto path = std::filesystem::temp_directory_path() / "voxface_motion_test.csv";
  exporting::ExportRequest request;
  request.animation = &a;
  csv_format->Write(request, path);
  EXPECT_EQ(ReadFile(path), csv.str());
  std::filesystem::remove(path);
  runtime::Animation broken = a;
  broken.states.pop_back();
  request.animation = &broken;
  EXPECT_THROW(exporting::FindFormat("json")->Write(request, path), Error);
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace vox::pipeline
