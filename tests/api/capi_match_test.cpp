// The C API (voxface.h) gives exactly the C++ API's motion, and its errors are per thread.
#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "api/api_test_util.h"
#include "voxface/voxface.h"

namespace voxface {
namespace {

TEST(ApiCMatch, SamplesAndFileEqualTheCppResult) {
  const std::vector<float> stereo = testing::Tone(44100, 2, 1.0);
  const auto wav = testing::Scratch() / "capi_match.wav";
  testing::WriteFloatWav(wav, stereo, 44100, 2);
  const Motion cpp = Animator(Model::Default(), {.soft = true}).Animate(stereo.data(), stereo.size(), 44100, 2);

  vf_model* model = nullptr;
  ASSERT_EQ(vf_model_load_default(&model), VF_OK);
  vf_animate_options options;
  vf_animate_options_init(&options);
  options.soft = 1;
  vf_motion* from_samples = nullptr;
  vf_motion* from_file = nullptr;
  ASSERT_EQ(vf_animate_samples(model, stereo.data(), stereo.size(), 44100, 2, &options, &from_samples), VF_OK);
  ASSERT_EQ(vf_animate_file(model, wav.string().c_str(), &options, &from_file), VF_OK) << vf_last_error();
  for (const vf_motion* c : {from_samples, from_file}) {
    ASSERT_EQ(vf_motion_frames(c), cpp.frames());
    ASSERT_EQ(vf_motion_point_count(c), cpp.point_count());
    ASSERT_EQ(vf_motion_components(c), cpp.components());
    const std::vector<double> points(vf_motion_points(c), vf_motion_points(c) + cpp.points().size());
    EXPECT_EQ(points, cpp.points());
    const std::vector<int> states(vf_motion_states(c), vf_motion_states(c) + cpp.frames());
    EXPECT_EQ(states, cpp.states());
    const std::vector<double> conf(vf_motion_confidence(c), vf_motion_confidence(c) + cpp.frames());
    EXPECT_EQ(conf, cpp.confidences());
    const std::vector<double> coef(vf_motion_coefficients(c), vf_motion_coefficients(c) + cpp.coefficients().size());
    EXPECT_EQ(coef, cpp.coefficients());
    EXPECT_STREQ(vf_motion_point_name(c, 5), cpp.point_names()[5].c_str());
  }
  // One animator for several inputs gives the same as the one-shot calls.
  vf_animator* animator = nullptr;
  ASSERT_EQ(vf_animator_new(model, &options, &animator), VF_OK);
  vf_model_free(model);  // the animator keeps its own reference
  vf_motion* again = nullptr;
  ASSERT_EQ(vf_animator_animate_samples(animator, stereo.data(), stereo.size(), 44100, 2, &again), VF_OK);
  EXPECT_EQ(std::memcmp(vf_motion_points(again), vf_motion_points(from_samples),
                        cpp.points().size() * sizeof(double)), 0);
  vf_motion_free(again);
  vf_animator_free(animator);
  vf_motion_free(from_samples);
  vf_motion_free(from_file);
}

TEST(ApiCMatch, LastErrorIsPerThread) {
  vf_model* model = nullptr;
  ASSERT_EQ(vf_model_load("/nonexistent/main.vxf", &model), VF_ERROR);
  std::string other;
  std::thread([&] {
    vf_model* m = nullptr;
    EXPECT_EQ(vf_model_load(nullptr, &m), VF_INVALID_ARGUMENT);
    other = vf_last_error();
  }).join();
  EXPECT_NE(std::string(vf_last_error()).find("/nonexistent/main.vxf"), std::string::npos) << vf_last_error();
  EXPECT_NE(other.find("vf_model_load: path is NULL"), std::string::npos) << other;
}

TEST(ApiCMatch, VersionAgrees) { EXPECT_EQ(std::string(vf_version()), Version()); }

}  // namespace
}  // namespace voxface
