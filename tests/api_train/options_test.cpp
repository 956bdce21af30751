// voxface::TrackOptions / TrainOptions: the option tables through the public API — every
// described option can be read and set back, bad keys and values name the key, and the defaults
// (described and held by a default-constructed object) are the known ones below.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "api/api_test_util.h"
#include "voxface/train.hpp"

namespace voxface {
namespace {

using testing::ErrorOf;

// The defaults as docs/options.md and the help texts promise them, written out here rather than
// read from the table under test, so that a changed default (the table's text or the struct's
// value) fails until it is changed here too, on purpose. The training table lifts the tracking
// fields (all but --init's, which names one video's points).
const std::map<std::string, std::string> kTrackDefaults = {
    {"tracker", "dlib"},
    {"landmark_model", "/usr/share/dlib/shape_predictor_68_face_landmarks.dat"},  // Debian's libdlib-data
    {"threads", "2"},
    {"track_smooth", "true"},
    {"landmark_subpixel", "16"},
    {"hybrid_prior_sd_iod", "0.01"},
    {"track_lip_channel", "lab-a"},
    {"track_passes", "3"},  // "a few" passes, TR-98-20 §2.1
    {"cascades", ""},
    {"init_points", ""},
};
const std::map<std::string, std::string> kTrainDefaults = {
    {"states", "24"},  // TR-98-20 §3.1's 24-state HMM
    {"estimator", "entropic"},
    {"seed", "1"},
    {"max_iterations", "100"},
    {"tolerance", "1e-06"},
    {"z_start", "0.0"},
    {"z_final", "1.0"},
    {"anneal_iterations", "20"},
    {"trimming", "true"},
    {"trim_interval", "5"},
    {"covariance_prior", "true"},
    {"variance_floor", "0.0001"},
    {"remap", "hard"},
    {"remap_variance_floor", "0.001"},
    {"pca_variance", "0.98"},
    {"pca_max_components", "0"},
    {"normalize_features", "true"},
    {"normalize_variance", "true"},
    {"denoise", "true"},
    {"phonetic", "false"},
    {"augment", "speed=0.9,speed=1.1,noise=15,rate=8000"},
    {"tracker", "dlib"},
    {"landmark_model", "/usr/share/dlib/shape_predictor_68_face_landmarks.dat"},
    {"threads", "2"},
    {"track_smooth", "true"},
    {"landmark_subpixel", "16"},
    {"hybrid_prior_sd_iod", "0.01"},
    {"track_lip_channel", "lab-a"},
    {"track_passes", "3"},
    {"cascades", ""},
    {"max_frame_mismatch", "1"},
    {"checkpoint", ""},
};

template <typename Options>
void CheckTable(const std::map<std::string, std::string>& known) {
  const std::vector<OptionInfo>& table = Options::Describe();
  ASSERT_FALSE(table.empty());
  std::set<std::string> keys, flags;
  const Options defaults;
  for (const OptionInfo& o : table) {
    EXPECT_TRUE(keys.insert(o.key).second) << o.key << " twice";
    if (!o.flag.empty()) {
      EXPECT_EQ(o.flag.rfind("--", 0), 0u) << o.flag;
      EXPECT_TRUE(flags.insert(o.flag).second) << o.flag << " twice";
    }
    EXPECT_FALSE(o.help.empty()) << o.key << ": every option says why its default is what it is";
    const auto want = known.find(o.key);
    if (want == known.end()) {
      ADD_FAILURE() << o.key << ": a new option: add its default to this test's list";
    } else {
      EXPECT_EQ(o.default_value, want->second) << o.key << ": the table describes another default";
      EXPECT_EQ(defaults.Get(o.key), want->second) << o.key << ": a default-constructed object holds another";
    }
    // Setting the default's text back is accepted and changes nothing.
    Options copy;
    copy.Set(o.key, o.default_value);
    EXPECT_EQ(copy.Get(o.key), o.default_value) << o.key;
    if (o.negated_flag) {
      EXPECT_TRUE(o.is_boolean) << o.key;
    }
    for (const std::string& c : o.choices) {
      copy.Set(o.key, c);
      EXPECT_EQ(copy.Get(o.key), c) << o.key;
    }
  }
  for (const auto& [key, value] : known) EXPECT_TRUE(keys.contains(key)) << key << ": no longer described";
  Options o;
  EXPECT_NE(ErrorOf([&] { o.Set("no_such_key", "1"); }).find("unknown option 'no_such_key'"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { o.Get("no_such_key"); }).find("no_such_key"), std::string::npos);
}

TEST(ApiTrackOptions, TableIsComplete) { CheckTable<TrackOptions>(kTrackDefaults); }
TEST(ApiTrainOptions, TableIsComplete) { CheckTable<TrainOptions>(kTrainDefaults); }

TEST(ApiTrainOptions, SetParsesByTypeAndNamesTheKey) {
  TrainOptions o;
  o.Set("states", "30");
  EXPECT_EQ(o.Get("states"), "30");
  o.Set("pca_variance", "0.9");
  EXPECT_EQ(o.Get("pca_variance"), "0.9");
  o.Set("trimming", "false");
  EXPECT_EQ(o.Get("trimming"), "false");
  o.Set("estimator", "ml");
  EXPECT_EQ(o.Get("estimator"), "ml");
  o.Set("tracker", "mesh");  // a tracking field, lifted into training
  EXPECT_EQ(o.Get("tracker"), "mesh");
  EXPECT_NE(ErrorOf([&] { o.Set("states", "3.5"); }).find("option 'states': '3.5' is not valid: expected an integer"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { o.Set("states", ""); }).find("'states'"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { o.Set("pca_variance", "nan"); }).find("expected a finite number"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { o.Set("trimming", "perhaps"); }).find("expected true or false"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { o.Set("estimator", "bayes"); }).find("expected one of entropic, ml"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { o.Set("seed", "-1"); }).find("non-negative"), std::string::npos);
  // A value of the right type but out of range is caught by Validate, naming the field.
  o.Set("states", "0");
  EXPECT_NE(ErrorOf([&] { o.Validate(); }).find("states must be >= 1"), std::string::npos);
  // Copies are independent.
  TrainOptions copy = o;
  copy.Set("states", "12");
  EXPECT_EQ(o.Get("states"), "0");
}

TEST(ApiTrainOptions, RecordedKeysAreTheProvenanceKeys) {
  // The keys models have carried since each option appeared: renaming one would orphan the
  // value in every model trained before.
  std::set<std::string> recorded;
  for (const OptionInfo& o : TrainOptions::Describe())
    if (o.recorded) recorded.insert(o.key);
  for (const char* key : {"states", "estimator", "seed", "max_iterations", "remap", "pca_variance", "tracker",
                          "track_passes", "track_lip_channel", "track_smooth", "max_frame_mismatch"})
    EXPECT_EQ(recorded.count(key), 1u) << key;
  for (const char* key : {"threads", "landmark_model", "cascades"}) EXPECT_EQ(recorded.count(key), 0u) << key;
}

}  // namespace
}  // namespace voxface
