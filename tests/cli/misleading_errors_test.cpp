// Errors that say what went wrong (issue 23, "Misleading errors"): each of these once reported
// another problem than the real one, or did the wrong thing quietly.
#include <gtest/gtest.h>

#include <string>

#include "common/shell_util.h"

namespace vox {
namespace {

namespace fs = std::filesystem;

// The default model records its training clips as ../shared/...; away from the repository the
// baselines cannot re-train, and eval says so before tracking anything, naming --no-baselines.
TEST(MisleadingErrors, EvalAwayFromTheTrainingClipsNamesNoBaselines) {
  const fs::path dir = testutil::ScratchDir("voxface_misleading");
  const auto [rc, out] = testutil::Shell("cd " + dir.string() + " && " + std::string(VOX_CLI_PATH) +
                                         " -q eval --model " + VOX_SOURCE_DIR + "/models/default.vxf no-such.mp4");
  EXPECT_EQ(rc, 1) << out;
  EXPECT_EQ(testutil::CountLines(out), 1) << out;
  EXPECT_NE(out.find("training clips"), std::string::npos) << out;
  EXPECT_NE(out.find("--no-baselines"), std::string::npos) << out;
  EXPECT_EQ(out.find("no-such.mp4"), std::string::npos) << "the test clip is not read first: " << out;
}

// A --cascades folder that is not there is that, not "no face found in frames 0-24".
TEST(MisleadingErrors, AMissingCascadesFolderIsNamed) {
  const fs::path dir = testutil::ScratchDir("voxface_misleading");
  const fs::path video = dir / "grey.mp4";
  if (!testutil::HaveFfmpeg()) GTEST_SKIP() << "ffmpeg not installed";
  ASSERT_EQ(testutil::Shell("ffmpeg -loglevel error -y -f lavfi -i color=c=gray:s=160x120:d=1 -pix_fmt yuv420p " +
                            video.string()).first,
            0);
  const auto [rc, out] = testutil::Cli("-q track " + video.string() + " --tracker mesh --cascades " +
                                       (dir / "no-cascades").string() + " -o " + (dir / "t.csv").string());
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("no-cascades (--cascades): no such folder"), std::string::npos) << out;
  EXPECT_EQ(out.find("no face found"), std::string::npos) << out;
}

// An output's folder must exist, demo figure8's too: --out /missing/deep makes no folders.
TEST(MisleadingErrors, DemoOutMakesOnlyItsOwnFolder) {
  const fs::path dir = testutil::ScratchDir("voxface_misleading");
  fs::remove_all(dir / "missing");
  const fs::path out = dir / "missing" / "deep";
  const auto [rc, text] = testutil::Cli("-q demo figure8 --out " + out.string());
  EXPECT_EQ(rc, 1) << text;
  EXPECT_NE(text.find(out.string() + ": cannot write here: the folder " + (dir / "missing").string() +
                      " does not exist"),
            std::string::npos)
      << text;
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

}  // namespace
}  // namespace vox
