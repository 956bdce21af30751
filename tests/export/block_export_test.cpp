// export::BlockExport (block_export.h): the writers' thread hands a writer's error back to the
// caller naming the file, leaves no file behind, and writes every block of a long motion in order.
#include "export/block_export.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>

#include "core/error.h"
#include "model/voxface_model.h"

namespace vox::exporting {
namespace {

const model::VoxfaceModel& BlockTestModel() {
  static const model::VoxfaceModel m = model::LoadModel(std::string(VOX_SOURCE_DIR) + "/models/default.vxf");
  return m;
}

// Writes each block's first frame index on a line; throws at frame `fail_at`'s block.
class IndexFormat final : public BlockFormat {
 public:
  explicit IndexFormat(std::int64_t fail_at) : fail_at_(fail_at) {}
  std::string name() const override { return "index"; }
  std::vector<std::string> extensions() const override { return {".index"}; }
  Needs needs() const override { return {.controls = controls::kMouth}; }
  std::unique_ptr<FrameWriter> Open(const ExportRequest&, std::int64_t, std::ostream& out) const override {
    class Writer final : public FrameWriter {
     public:
      Writer(std::ostream& out, std::int64_t fail_at) : out_(out), fail_at_(fail_at) {}
      void Block(const ExportRequest& r, std::int64_t first) override {
        if (first == fail_at_) Fail("no room left");
        out_ << first << ' ' << r.animation->frames() << ' ' << r.controls(controls::kMouth).shapes.size() << '\n';
      }
      void Finish(const ExportRequest& end) override { out_ << "cues " << !end.controls(controls::kMouth).cues.empty() << '\n'; }

     private:
      std::ostream& out_;
      std::int64_t fail_at_;
    };
    return std::make_unique<Writer>(out, fail_at_);
  }

 private:
  std::int64_t fail_at_;
};

runtime::MotionBlock StillBlock(std::int64_t first, Eigen::Index n) {
  const model::VoxfaceModel& m = BlockTestModel();
  runtime::MotionBlock b;
  b.first = first;
  b.states.assign(static_cast<std::size_t>(n), 0);
  b.confidence = Eigen::VectorXd::Ones(n);
  b.coefficients = Eigen::MatrixXd::Zero(n, m.face_space.components());
  b.points = m.face_space.ToPoints(b.coefficients);
  return b;
}

runtime::Animation HeadOf(const model::VoxfaceModel& m) {
  runtime::Animation h;
  h.frame_rate = m.frame_rate;
  h.point_names = m.face_space.point_names();
  return h;
}

std::filesystem::path ScratchPath(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("voxface_block_export_" + std::to_string(getpid()) + "_" + name);
}

TEST(BlockExport, WritesEveryBlockInOrder) {
  const auto path = ScratchPath("ok.index");
  BlockExport out(BlockTestModel(), {{std::make_shared<IndexFormat>(-1), path, {}}});
  out.Begin(HeadOf(BlockTestModel()), 50);
  for (int k = 0; k < 10; ++k) out.Block(StillBlock(5 * k, 5));
  out.End();
  std::ifstream f(path);
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::string want;
  for (int k = 0; k < 10; ++k) want += std::to_string(5 * k) + " 5 5\n";
  EXPECT_EQ(text, want + "cues 1\n");
  std::filesystem::remove(path);
}

TEST(BlockExport, AWritersErrorReachesTheCallerWithNoFileLeft) {
  const auto path = ScratchPath("fails.index");
  try {
    BlockExport out(BlockTestModel(), {{std::make_shared<IndexFormat>(15), path, {}}});
    out.Begin(HeadOf(BlockTestModel()), 50);
    for (int k = 0; k < 10; ++k) out.Block(StillBlock(5 * k, 5));
    out.End();
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = DescribeException(e);
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find("no room left"), std::string::npos) << what;
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path()))
    EXPECT_EQ(entry.path().filename().string().find(path.filename().string() + ".tmp"), std::string::npos);
}

}  // namespace
}  // namespace vox::exporting
